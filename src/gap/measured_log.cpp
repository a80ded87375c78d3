#include "gap/measured_log.h"

#include <sstream>
#include <stdexcept>

#include "gap/measurement.h"
#include "gap/record_checks.h"

namespace hongsim::gap {

io::FlightLog read_measured_log(const std::filesystem::path& path, double duration_s) {
  io::FlightLog log = io::read_flight_log(path, measured_columns());
  // Radians: attitude within +-pi (a few LSB over), rotor angle within [0, 2 pi), elevon commands
  // within the servo's +-60 deg catalogue limit, body rates below 35 rad/s (2000 deg/s, the
  // gyro's full scale): a value beyond is a column logged in degrees.
  const std::vector<RadianBound> bounds = {
      {"roll", -3.15, 3.15},        {"pitch", -3.15, 3.15},       {"yaw", -3.15, 3.15},
      {"sp_roll", -3.15, 3.15},     {"sp_pitch", -3.15, 3.15},    {"sp_yaw", -6.3, 6.3},
      {"rotor_angle1", -0.01, 6.3}, {"rotor_angle2", -0.01, 6.3}, {"phi1", -6.3, 6.3},
      {"phi2", -6.3, 6.3},          {"servo_cmd1", -1.05, 1.05},  {"servo_cmd2", -1.05, 1.05},
      {"rate_x", -35, 35},          {"rate_y", -35, 35},          {"rate_z", -35, 35}};
  check_record(path, log, measured_columns(), bounds);
  const auto& t = log.column("t");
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
