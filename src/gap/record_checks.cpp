#include "gap/record_checks.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "io/atomic_file.h"

namespace hongsim::gap {

void record_error(const std::filesystem::path& path, const std::string& column, std::size_t row, const std::string& message) {
  std::ostringstream os;
  os << path.string() << ": column '" << column << "', row " << row + 1 << ": " << message;
  throw std::runtime_error(os.str());
}

void check_record(const std::filesystem::path& path, const io::FlightLog& log, const std::vector<std::string>& columns,
                  const std::vector<RadianBound>& bounds) {
  if (log.rows() < 10) throw std::runtime_error(path.string() + ": " + std::to_string(log.rows()) + " rows: too short to compare");
  for (const auto& name : columns) {
    const auto& v = log.column(name);
    for (std::size_t r = 0; r < v.size(); ++r)
      if (!std::isfinite(v[r])) record_error(path, name, r, "not a finite number");
  }
  const auto& t = log.column("t");
  for (std::size_t r = 1; r < t.size(); ++r)
    if (!(t[r] > t[r - 1]))
      record_error(path, "t", r, "time does not increase (" + std::to_string(t[r - 1]) + " then " + std::to_string(t[r]) + ")");
  for (const auto& b : bounds) {
    const auto& v = log.column(b.column);
    for (std::size_t r = 0; r < v.size(); ++r)
      if (v[r] < b.lo || v[r] > b.hi) {
        std::ostringstream os;
        os << "value " << v[r] << " is outside [" << b.lo << ", " << b.hi << "]: expected radians (degrees logged?)";
        record_error(path, b.column, r, os.str());
      }
  }
}

void write_record_csv(const std::filesystem::path& path, const io::FlightLog& log, const std::vector<std::string>& columns) {
  io::require_columns(log, columns, path);
  std::vector<const std::vector<double>*> data;
  for (const auto& c : columns) data.push_back(&log.column(c));
  std::ostringstream os;
  os.precision(17);
  for (std::size_t c = 0; c < columns.size(); ++c) os << (c ? "," : "") << columns[c];
  os << "\n";
  for (std::size_t r = 0; r < log.rows(); ++r) {
    for (std::size_t c = 0; c < data.size(); ++c) os << (c ? "," : "") << (*data[c])[r];
    os << "\n";
  }
  io::write_file_atomically(path, os.str());
}

}  // namespace hongsim::gap
