#include "gap/measurement.h"

#include <Eigen/Geometry>

#include <cmath>
#include <random>

#include "fsw/frames.h"
#include "gap/record_checks.h"

namespace hongsim::gap {
namespace {

std::vector<double>& col(io::FlightLog& log, const std::string& name) {
  for (std::size_t c = 0; c < log.columns.size(); ++c)
    if (log.columns[c] == name) return log.data[c];
  throw std::runtime_error("measure: no column '" + name + "'");
}

}  // namespace

const std::vector<std::string>& measured_columns() {
  static const std::vector<std::string> cols = [] {
    std::vector<std::string> c;
    for (const auto& name : io::flight_log_required_columns())
      if (name != "servo_pos1" && name != "servo_pos2") c.push_back(name);
    return c;
  }();
  return cols;
}

io::FlightLog measure(const io::FlightLog& truth, const MeasurementNoise& nz, std::uint64_t seed) {
  io::require_columns(truth, io::flight_log_required_columns());
  io::FlightLog out;
  out.path = truth.path;
  for (const auto& name : measured_columns()) {
    out.columns.push_back(name);
    out.data.push_back(truth.column(name));
  }
  if (nz.imu_readings && truth.has_column("imu_gyro_x")) {
    const char* axes[] = {"x", "y", "z"};
    for (const char* a : axes) {
      col(out, std::string("rate_") + a) = truth.column(std::string("imu_gyro_") + a);
      col(out, std::string("acc_") + a) = truth.column(std::string("imu_acc_") + a);
    }
  }
  const std::size_t n = out.rows();
  std::mt19937_64 rng(seed ^ 0x6d656173ULL);  // "meas": independent of the flight's own noise
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto& t = out.column("t");

  // Mocap pose: sampled at its rate, held between samples; its noise drawn per sample.
  auto &px = col(out, "pos_x"), &py = col(out, "pos_y"), &pz = col(out, "pos_z");
  auto &qw = col(out, "quat_w"), &qx = col(out, "quat_x"), &qy = col(out, "quat_y"), &qz = col(out, "quat_z");
  auto &roll = col(out, "roll"), &pitch = col(out, "pitch"), &yaw = col(out, "yaw");
  long sample = -1;
  double held[7] = {0, 0, 0, 1, 0, 0, 0};
  for (std::size_t r = 0; r < n; ++r) {
    const long k = static_cast<long>(std::floor(t[r] * nz.mocap_rate_hz + 1e-9));
    if (k != sample) {
      sample = k;
      held[0] = px[r] + nz.position_sigma_m * normal(rng);
      held[1] = py[r] + nz.position_sigma_m * normal(rng);
      held[2] = pz[r] + nz.position_sigma_m * normal(rng);
      const Eigen::Vector3d e(nz.attitude_sigma_rad * normal(rng), nz.attitude_sigma_rad * normal(rng),
                              nz.attitude_sigma_rad * normal(rng));
      Eigen::Quaterniond q_WB(qw[r], qx[r], qy[r], qz[r]);
      // Noise as a small rotation in the body frame.
      const double angle = e.norm();
      const Eigen::Quaterniond dq = angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, e / angle))
                                              : Eigen::Quaterniond::Identity();
      q_WB = (q_WB * dq).normalized();
      held[3] = q_WB.w(); held[4] = q_WB.x(); held[5] = q_WB.y(); held[6] = q_WB.z();
    }
    px[r] = held[0]; py[r] = held[1]; pz[r] = held[2];
    qw[r] = held[3]; qx[r] = held[4]; qy[r] = held[5]; qz[r] = held[6];
    const double q[4] = {held[3], held[4], held[5], held[6]};
    const Eigen::Vector3d rpy = frames::euler_rpy(frames::q_NB_from_world(q));
    roll[r] = rpy[0]; pitch[r] = rpy[1]; yaw[r] = rpy[2];
  }
  for (const char* v : {"vel_x", "vel_y", "vel_z"})
    for (double& x : col(out, v)) x += nz.velocity_sigma_m_s * normal(rng);
  const double lsb = 2 * M_PI / std::ldexp(1.0, nz.encoder_bits);
  for (const char* a : {"rotor_angle1", "rotor_angle2"})
    for (double& x : col(out, a)) x = std::floor(x / lsb) * lsb;
  for (double& x : col(out, "battery_v")) x += nz.battery_v_sigma * normal(rng);
  for (double& x : col(out, "battery_a")) x += nz.battery_a_sigma * normal(rng);
  return out;
}

void write_measured_log(const std::filesystem::path& path, const io::FlightLog& log) {
  write_record_csv(path, log, log.columns);
}

}  // namespace hongsim::gap
