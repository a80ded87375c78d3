#pragma once
// What every reader of measured records (flight logs, stand logs) checks before trusting one,
// and how hongsim writes such a record. Each failure is one line naming the file, the column
// and the row (1-based data row, the header being row 0).
#include <filesystem>
#include <string>
#include <vector>

#include "io/flight_log.h"

namespace hongsim::gap {

// The range a column in radians stays within; a value beyond it is a column logged in degrees.
struct RadianBound {
  const char* column;
  double lo, hi;
};

// At least 10 rows, every value of `columns` finite, time strictly increasing, every bounded
// column inside its bounds.
void check_record(const std::filesystem::path& path, const io::FlightLog& log, const std::vector<std::string>& columns,
                  const std::vector<RadianBound>& bounds);

// Throws the one-line error for column `column`, data row index `row` (0-based).
[[noreturn]] void record_error(const std::filesystem::path& path, const std::string& column, std::size_t row,
                               const std::string& message);

// `columns` of `log` as CSV, 17 significant digits, written atomically (a complete file or none).
void write_record_csv(const std::filesystem::path& path, const io::FlightLog& log, const std::vector<std::string>& columns);

}  // namespace hongsim::gap
