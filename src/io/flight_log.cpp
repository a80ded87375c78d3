#include "io/flight_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "io/one_line.h"
#include "io/read_file.h"

namespace hongsim::io {
namespace {

// Longest shortest-round-trip double: "-2.2250738585072014e-308" is 24 characters.
constexpr std::size_t kMaxCharsPerValue = 32;

std::string_view trim(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

// `fields` is reused across lines so reading does not allocate per line.
void split_fields(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return;
    start = comma + 1;
  }
}

void validate_column_names(const std::filesystem::path& path,
                           const std::vector<std::string>& columns) {
  if (columns.empty()) throw std::runtime_error(path.string() + ": no columns");
  std::set<std::string_view> seen;
  for (const std::string& name : columns) {
    if (name.empty() || trim(name) != name ||
        name.find_first_of(",\"\n") != std::string::npos) {
      throw std::runtime_error(path.string() + ": invalid column name '" + name + "'");
    }
    if (!seen.insert(name).second) {
      throw std::runtime_error(path.string() + ": duplicate column '" + name + "'");
    }
  }
}

}  // namespace

const std::vector<std::string>& flight_log_required_columns() {
  static const std::vector<std::string> columns = {
      "t",
      "pos_x", "pos_y", "pos_z",
      "quat_w", "quat_x", "quat_y", "quat_z",
      "vel_x", "vel_y", "vel_z",
      "rate_x", "rate_y", "rate_z",
      "acc_x", "acc_y", "acc_z",
      "roll", "pitch", "yaw",
      "sp_pos_x", "sp_pos_y", "sp_pos_z",
      "sp_roll", "sp_pitch", "sp_yaw",
      "thrust_cmd",
      "tau_cmd_x", "tau_cmd_y", "tau_cmd_z",
      "C1", "C2", "A1", "A2", "phi1", "phi2", "U1", "U2",
      "rotor_angle1", "rotor_angle2",
      "rotor_speed1", "rotor_speed2",
      "servo_cmd1", "servo_cmd2", "servo_pos1", "servo_pos2",
      "battery_v", "battery_a",
  };
  return columns;
}

std::vector<std::string> flight_log_columns(const std::vector<std::string>& extra) {
  std::vector<std::string> columns = flight_log_required_columns();
  columns.insert(columns.end(), extra.begin(), extra.end());
  return columns;
}

// ---- writer ----

CsvLogWriter::CsvLogWriter(std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {
  validate_column_names(path_, columns_);
  buffer_.resize(columns_.size() * kMaxCharsPerValue + 1);

  if (path_.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(path_.parent_path(), ec);
    if (ec) {
      throw std::runtime_error(path_.string() + ": cannot create directory " +
                               path_.parent_path().string() + ": " + ec.message());
    }
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    throw std::runtime_error(path_.string() + ": cannot write: " + std::strerror(errno));
  }

  std::string header;
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (c > 0) header += ',';
    header += columns_[c];
  }
  header += '\n';
  write_all(header.data(), header.size());
}

CsvLogWriter::~CsvLogWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvLogWriter::write_row(const double* values) {
  if (fd_ < 0) throw std::runtime_error(path_.string() + ": write after close");
  char* p = buffer_.data();
  char* const end = buffer_.data() + buffer_.size();
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (c > 0) *p++ = ',';
    const double v = values[c];
    if (std::isnan(v)) {  // one spelling for every NaN ("-nan" confuses other readers)
      std::memcpy(p, "nan", 3);
      p += 3;
      continue;
    }
    // Cannot fail: the buffer holds kMaxCharsPerValue per column.
    p = std::to_chars(p, end, v).ptr;
  }
  *p++ = '\n';
  write_all(buffer_.data(), static_cast<std::size_t>(p - buffer_.data()));
  ++rows_written_;
}

void CsvLogWriter::write_row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw std::runtime_error(path_.string() + ": row has " + std::to_string(values.size()) +
                             " values, expected " + std::to_string(columns_.size()));
  }
  write_row(values.data());
}

void CsvLogWriter::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    throw std::runtime_error(path_.string() + ": close failed: " + std::strerror(errno));
  }
}

void CsvLogWriter::write_all(const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      throw std::runtime_error(path_.string() + ": write failed: " + std::strerror(errno));
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

// ---- reader ----

bool FlightLog::has_column(const std::string& name) const {
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

const std::vector<double>& FlightLog::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) {
    throw std::runtime_error(path.string() + ": no column '" + name + "'");
  }
  return data.at(static_cast<std::size_t>(it - columns.begin()));
}

FlightLog read_flight_log(const std::filesystem::path& path) {
  return read_flight_log(path, flight_log_required_columns());
}

FlightLog read_flight_log(const std::filesystem::path& path,
                          const std::vector<std::string>& required) {
  const std::string text = read_file(path);

  FlightLog log;
  log.path = path;
  const std::string where = path.string() + ":";

  std::vector<std::string_view> fields;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  bool have_header = false;
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    const std::string_view line(text.data() + pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (trim(line).empty()) continue;

    split_fields(line, fields);
    if (!have_header) {
      for (std::string_view f : fields) log.columns.emplace_back(f);
      std::set<std::string_view> seen;
      for (const std::string& name : log.columns) {
        if (name.empty()) {
          throw std::runtime_error(where + std::to_string(line_no) + ": empty column name");
        }
        if (!seen.insert(name).second) {
          throw std::runtime_error(where + std::to_string(line_no) + ": duplicate column '" + io::quoted(name) + "'");
        }
      }
      log.data.resize(log.columns.size());
      have_header = true;
      continue;
    }

    if (fields.size() != log.columns.size()) {
      throw std::runtime_error(where + std::to_string(line_no) + ": expected " +
                               std::to_string(log.columns.size()) + " fields, got " +
                               std::to_string(fields.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      std::string_view f = fields[c];
      if (!f.empty() && f.front() == '+') f.remove_prefix(1);  // from_chars rejects '+'
      double v = 0.0;
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
      if (f.empty() || ec != std::errc() || end != f.data() + f.size()) {
        throw std::runtime_error(where + std::to_string(line_no) + ": column " + io::quoted(log.columns[c]) +
                                 ": not a number: '" + io::quoted(fields[c]) + "'");
      }
      log.data[c].push_back(v);
    }
  }
  if (!have_header) throw std::runtime_error(path.string() + ": empty file (no header row)");

  require_columns(log, required, path);
  return log;
}

void require_columns(const FlightLog& log, const std::vector<std::string>& names,
                     const std::filesystem::path& path) {
  std::string missing;
  for (const std::string& name : names) {
    if (log.has_column(name)) continue;
    if (!missing.empty()) missing += ", ";
    missing += name;
  }
  if (!missing.empty()) {
    throw std::runtime_error(path.string() + ": missing required columns: " + missing);
  }
}

void require_columns(const FlightLog& log, const std::vector<std::string>& names) {
  require_columns(log, names, log.path);
}

}  // namespace hongsim::io
