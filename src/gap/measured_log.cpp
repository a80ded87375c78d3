#include "gap/measured_log.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "gap/measurement.h"

namespace hongsim::gap {
namespace {

[[noreturn]] void fail(const std::filesystem::path& p, const std::string& col, std::size_t row, const std::string& msg) {
  std::ostringstream os;
  os << p.string() << ": column '" << col << "', row " << row + 1 << ": " << msg;
  throw std::runtime_error(os.str());
}

}  // namespace

io::FlightLog read_measured_log(const std::filesystem::path& path, double duration_s) {
  io::FlightLog log = io::read_flight_log(path, measured_columns());
  if (log.rows() < 10) throw std::runtime_error(path.string() + ": " + std::to_string(log.rows()) + " rows: too short to compare");
  for (const auto& name : measured_columns()) {
    const auto& v = log.column(name);
    for (std::size_t r = 0; r < v.size(); ++r)
      if (!std::isfinite(v[r])) fail(path, name, r, "not a finite number");
  }
  const auto& t = log.column("t");
  for (std::size_t r = 1; r < t.size(); ++r)
    if (!(t[r] > t[r - 1])) fail(path, "t", r, "time does not increase (" + std::to_string(t[r - 1]) + " then " + std::to_string(t[r]) + ")");
  // Radians: attitude within +-pi (a few LSB over), rotor angle within [0, 2 pi), elevon commands
  // within the servo's +-60 deg catalogue limit, body rates below 35 rad/s (2000 deg/s, the
  // gyro's full scale): a value beyond is a column logged in degrees.
  struct Bound { const char* col; double lo, hi; };
  const Bound bounds[] = {{"roll", -3.15, 3.15},        {"pitch", -3.15, 3.15},         {"yaw", -3.15, 3.15},
                          {"sp_roll", -3.15, 3.15},     {"sp_pitch", -3.15, 3.15},      {"sp_yaw", -6.3, 6.3},
                          {"rotor_angle1", -0.01, 6.3}, {"rotor_angle2", -0.01, 6.3},   {"phi1", -6.3, 6.3},
                          {"phi2", -6.3, 6.3},          {"servo_cmd1", -1.05, 1.05},    {"servo_cmd2", -1.05, 1.05},
                          {"rate_x", -35, 35},          {"rate_y", -35, 35},            {"rate_z", -35, 35}};
  for (const auto& b : bounds) {
    const auto& v = log.column(b.col);
    for (std::size_t r = 0; r < v.size(); ++r)
      if (v[r] < b.lo || v[r] > b.hi) {
        std::ostringstream os;
        os << "value " << v[r] << " is outside [" << b.lo << ", " << b.hi << "]: expected radians (degrees logged?)";
        fail(path, b.col, r, os.str());
      }
  }
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (t.back() + 2 * dt < duration_s) {
    std::ostringstream os;
    os << path.string() << ": the log ends at t = " << t.back() << " s, before the scenario's " << duration_s
       << " s (shorten the scenario with --set duration=" << t.back() << ")";
    throw std::runtime_error(os.str());
  }
  return log;
}

}  // namespace hongsim::gap
