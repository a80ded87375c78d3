// The flight log CSV (DESIGN §7): SI units, radians, a header row, one row per log tick.
// It is also the format of "measured" flight data fed to the gap workflow, so the reader
// accepts extra columns in any order and rejects missing required ones by name.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace hongsim::io {

// The columns every flight log has, in the order the simulator writes them.
const std::vector<std::string>& flight_log_required_columns();

// The required columns followed by `extra` (e.g. per-effect diagnostics).
std::vector<std::string> flight_log_columns(const std::vector<std::string>& extra = {});

// Appends rows of doubles to a CSV file.
//
// The log is written straight to its final path, not through a temp file and rename: it is
// a journal, and a simulation that crashes or is killed must leave behind every row written
// so far, which is exactly what one needs to debug it. Each row goes to the OS with one
// write(2) as it is written, so it survives a crash of this process (not of the machine:
// there is no fsync per row, that would cost milliseconds per tick).
//
// Numbers are written as the shortest text that reads back bit-exact (std::to_chars); every
// NaN is written as "nan", infinities as "inf"/"-inf". write_row does not allocate: the
// text buffer is sized at construction for the longest possible row.
//
// Neither copyable nor movable (it owns a file descriptor); hold it in std::optional or
// std::unique_ptr if it must be created later.
class CsvLogWriter {
 public:
  // Creates parent directories, truncates the file and writes the header. Column names must
  // be non-empty, unique and free of commas, quotes, newlines and surrounding blanks.
  CsvLogWriter(std::filesystem::path path, std::vector<std::string> columns);
  ~CsvLogWriter();
  CsvLogWriter(const CsvLogWriter&) = delete;
  CsvLogWriter& operator=(const CsvLogWriter&) = delete;

  // `values` points to exactly column_count() doubles, in column order.
  void write_row(const double* values);
  // Checked variant for call sites that are not hot.
  void write_row(const std::vector<double>& values);

  // Closes the file and reports any error; the destructor closes silently.
  void close();

  const std::filesystem::path& path() const { return path_; }
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t column_count() const { return columns_.size(); }
  std::size_t rows_written() const { return rows_written_; }

 private:
  void write_all(const char* data, std::size_t size);

  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::vector<char> buffer_;  // one formatted row
  std::size_t rows_written_ = 0;
  int fd_ = -1;
};

// A CSV log held in memory, column-major: data[c][r] is row r of columns[c]. Column-major
// because analysis works on whole signals (column("pos_x")), never on a single tick.
struct FlightLog {
  std::filesystem::path path;  // where it was read from; names the file in errors
  std::vector<std::string> columns;
  std::vector<std::vector<double>> data;

  std::size_t rows() const { return data.empty() ? 0 : data.front().size(); }
  bool has_column(const std::string& name) const;
  // Throws std::runtime_error "<path>: no column '<name>'" if absent.
  const std::vector<double>& column(const std::string& name) const;
};

// Reads a flight log and requires flight_log_required_columns().
FlightLog read_flight_log(const std::filesystem::path& path);

// Reads any CSV of doubles with a header row and requires `required` (pass {} to require
// nothing). Fields may carry surrounding blanks; "nan"/"inf" in any case are accepted;
// blank lines are skipped. A row with the wrong number of fields or a field that is not a
// number throws std::runtime_error "<path>:<line>: ...".
FlightLog read_flight_log(const std::filesystem::path& path,
                          const std::vector<std::string>& required);

// Throws one std::runtime_error naming every missing column, e.g.
// "log.csv: missing required columns: pos_x, quat_w".
void require_columns(const FlightLog& log, const std::vector<std::string>& names,
                     const std::filesystem::path& path);
// Same, naming log.path.
void require_columns(const FlightLog& log, const std::vector<std::string>& names);

}  // namespace hongsim::io
