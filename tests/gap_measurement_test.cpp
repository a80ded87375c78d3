// What the aircraft logs (src/gap/measurement.h): measure() keeps exactly the measured
// columns (no servo hinge angles), holds the mocap pose between its 100 Hz samples, adds noise
// of the configured size, quantises the rotor angles to the AS5600's 12 bits, is deterministic
// for a seed, and write_measured_log reads back bit-exact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>

#include "fsw/frames.h"
#include "gap/measurement.h"
#include "io/flight_log.h"
#include "support/scratch_dir.h"

namespace hongsim::gap {
namespace {

using testing_support::ScratchDir;

constexpr double kLogRate = 200;  // the simulator's log rate

std::vector<double>& col(io::FlightLog& log, const std::string& name) {
  const auto it = std::find(log.columns.begin(), log.columns.end(), name);
  if (it == log.columns.end()) throw std::runtime_error("no column " + name);
  return log.data[it - log.columns.begin()];
}

// A simulator-format log: constant position, a slow yaw, spinning rotors, 24 V.
io::FlightLog truth_log(double duration_s) {
  io::FlightLog log;
  log.columns = io::flight_log_required_columns();
  const std::size_t n = static_cast<std::size_t>(duration_s * kLogRate);
  log.data.assign(log.columns.size(), std::vector<double>(n, 0.0));
  for (std::size_t r = 0; r < n; ++r) {
    const double t = r / kLogRate;
    col(log, "t")[r] = t;
    col(log, "pos_x")[r] = 0.3;
    col(log, "pos_y")[r] = -0.2;
    col(log, "pos_z")[r] = 1.0;
    const double half = 0.05 * t;  // yaw about world z at 0.1 rad/s
    col(log, "quat_w")[r] = std::cos(half);
    col(log, "quat_z")[r] = std::sin(half);
    col(log, "vel_x")[r] = 0.1;
    col(log, "rotor_angle1")[r] = std::fmod(300.0 * t, 2 * M_PI);
    col(log, "rotor_angle2")[r] = std::fmod(310.0 * t + 1.0, 2 * M_PI);
    col(log, "battery_v")[r] = 24.0;
    col(log, "battery_a")[r] = 15.0;
    col(log, "servo_pos1")[r] = 0.1;
    col(log, "servo_pos2")[r] = -0.1;
  }
  return log;
}

double stddev(const std::vector<double>& v, double mean) {
  double s = 0;
  for (double x : v) s += (x - mean) * (x - mean);
  return std::sqrt(s / v.size());
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(GapMeasurement, KeepsExactlyTheMeasuredColumns) {
  const auto& cols = measured_columns();
  const auto& all = io::flight_log_required_columns();
  EXPECT_EQ(cols.size(), all.size() - 2);
  EXPECT_EQ(std::count(cols.begin(), cols.end(), "servo_pos1"), 0);
  EXPECT_EQ(std::count(cols.begin(), cols.end(), "servo_pos2"), 0);
  EXPECT_EQ(cols.front(), "t");
  for (const auto& c : cols) EXPECT_EQ(std::count(all.begin(), all.end(), c), 1) << c;
  io::FlightLog truth = truth_log(1.0);
  truth.columns.push_back("diag_inflow");  // a simulator diagnostic: no aircraft records it
  truth.data.push_back(std::vector<double>(truth.rows(), 1.0));
  const io::FlightLog m = measure(truth, MeasurementNoise{}, 1);
  EXPECT_EQ(m.columns, cols);
  EXPECT_EQ(m.rows(), truth.rows());
  EXPECT_EQ(m.column("t"), truth.column("t"));
}

TEST(GapMeasurement, RequiresTheSimulatorColumns) {
  io::FlightLog truth = truth_log(0.5);
  const auto it = std::find(truth.columns.begin(), truth.columns.end(), "quat_w");
  truth.data.erase(truth.data.begin() + (it - truth.columns.begin()));
  truth.columns.erase(it);
  EXPECT_THROW(measure(truth, MeasurementNoise{}, 1), std::runtime_error);
}

TEST(GapMeasurement, HoldsThePoseBetweenMocapSamples) {
  const io::FlightLog truth = truth_log(2.0);
  const io::FlightLog m = measure(truth, MeasurementNoise{}, 4);
  const auto& t = m.column("t");
  const char* pose[] = {"pos_x", "pos_y", "pos_z", "quat_w", "quat_x", "quat_y", "quat_z", "roll", "pitch", "yaw"};
  int samples = 1;
  for (std::size_t r = 1; r < m.rows(); ++r) {
    const bool same_sample = std::floor(t[r] * 100 + 1e-9) == std::floor(t[r - 1] * 100 + 1e-9);
    if (!same_sample) ++samples;
    for (const char* c : pose) {
      if (same_sample) {
        EXPECT_TRUE(same_bits(m.column(c)[r], m.column(c)[r - 1])) << c << " row " << r;
      } else if (std::string(c).rfind("pos", 0) == 0) {
        EXPECT_NE(m.column(c)[r], m.column(c)[r - 1]) << c << " row " << r << ": a new sample, new noise";
      }
    }
  }
  EXPECT_EQ(samples, 200);  // 2 s at 100 Hz
  // The IMU and the rest are not held: the truth's own vel_x (constant) gets fresh noise per row.
  int vel_repeats = 0;
  for (std::size_t r = 1; r < m.rows(); ++r) vel_repeats += m.column("vel_x")[r] == m.column("vel_x")[r - 1];
  EXPECT_EQ(vel_repeats, 0);
}

TEST(GapMeasurement, AttitudeColumnsMatchTheHeldQuaternion) {
  const io::FlightLog m = measure(truth_log(1.0), MeasurementNoise{}, 5);
  for (std::size_t r = 0; r < m.rows(); r += 7) {
    const double q[4] = {m.column("quat_w")[r], m.column("quat_x")[r], m.column("quat_y")[r], m.column("quat_z")[r]};
    EXPECT_NEAR(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3], 1.0, 1e-12);
    const Eigen::Vector3d rpy = frames::euler_rpy(frames::q_NB_from_world(q));
    EXPECT_NEAR(m.column("roll")[r], rpy[0], 1e-12);
    EXPECT_NEAR(m.column("pitch")[r], rpy[1], 1e-12);
    EXPECT_NEAR(m.column("yaw")[r], rpy[2], 1e-12);
  }
}

TEST(GapMeasurement, NoiseHasTheConfiguredSize) {
  const io::FlightLog truth = truth_log(40.0);  // 4000 mocap samples
  const MeasurementNoise nz;
  const io::FlightLog m = measure(truth, nz, 6);
  const auto& t = m.column("t");
  std::vector<double> dx, dy, dz, angle;
  for (std::size_t r = 0; r < m.rows(); ++r) {
    if (r > 0 && std::floor(t[r] * 100 + 1e-9) == std::floor(t[r - 1] * 100 + 1e-9)) continue;  // one per sample
    dx.push_back(m.column("pos_x")[r] - truth.column("pos_x")[r]);
    dy.push_back(m.column("pos_y")[r] - truth.column("pos_y")[r]);
    dz.push_back(m.column("pos_z")[r] - truth.column("pos_z")[r]);
    const Eigen::Quaterniond qt(truth.column("quat_w")[r], truth.column("quat_x")[r], truth.column("quat_y")[r],
                                truth.column("quat_z")[r]);
    const Eigen::Quaterniond qm(m.column("quat_w")[r], m.column("quat_x")[r], m.column("quat_y")[r], m.column("quat_z")[r]);
    angle.push_back(qt.angularDistance(qm));
  }
  ASSERT_EQ(dx.size(), 4000u);
  for (const auto* d : {&dx, &dy, &dz}) {
    double mean = 0;
    for (double x : *d) mean += x / d->size();
    EXPECT_NEAR(mean, 0.0, 5 * nz.position_sigma_m / std::sqrt(d->size()));
    EXPECT_NEAR(stddev(*d, 0.0), nz.position_sigma_m, 0.2 * nz.position_sigma_m);
  }
  // Rotation noise: three components of sigma each, so the angle's RMS is sqrt(3) sigma.
  double ms = 0;
  for (double a : angle) ms += a * a / angle.size();
  EXPECT_NEAR(std::sqrt(ms), std::sqrt(3.0) * nz.attitude_sigma_rad, 0.2 * std::sqrt(3.0) * nz.attitude_sigma_rad);

  auto noise_of = [&](const char* c) {
    std::vector<double> d;
    for (std::size_t r = 0; r < m.rows(); ++r) d.push_back(m.column(c)[r] - truth.column(c)[r]);
    return stddev(d, 0.0);
  };
  EXPECT_NEAR(noise_of("vel_x"), nz.velocity_sigma_m_s, 0.1 * nz.velocity_sigma_m_s);
  EXPECT_NEAR(noise_of("vel_z"), nz.velocity_sigma_m_s, 0.1 * nz.velocity_sigma_m_s);
  EXPECT_NEAR(noise_of("battery_v"), nz.battery_v_sigma, 0.1 * nz.battery_v_sigma);
  EXPECT_NEAR(noise_of("battery_a"), nz.battery_a_sigma, 0.1 * nz.battery_a_sigma);
  // Untouched columns pass through.
  EXPECT_EQ(m.column("thrust_cmd"), truth.column("thrust_cmd"));
  EXPECT_EQ(m.column("rate_x"), truth.column("rate_x"));
}

TEST(GapMeasurement, NoiseScalesWithTheConfiguration) {
  const io::FlightLog truth = truth_log(2.0);
  MeasurementNoise quiet;
  quiet.position_sigma_m = 0;
  quiet.attitude_sigma_rad = 0;
  quiet.velocity_sigma_m_s = 0;
  quiet.battery_v_sigma = 0;
  quiet.battery_a_sigma = 0;
  const io::FlightLog m = measure(truth, quiet, 7);
  const auto& t = m.column("t");
  for (std::size_t r = 0; r < m.rows(); ++r) {
    EXPECT_EQ(m.column("pos_x")[r], truth.column("pos_x")[r]);
    EXPECT_EQ(m.column("vel_x")[r], truth.column("vel_x")[r]);
    EXPECT_EQ(m.column("battery_v")[r], truth.column("battery_v")[r]);
    // Held: the pose of the row that opened the current mocap sample.
    std::size_t first = r;
    while (first > 0 && std::floor(t[first - 1] * 100 + 1e-9) == std::floor(t[r] * 100 + 1e-9)) --first;
    EXPECT_NEAR(m.column("quat_z")[r], truth.column("quat_z")[first], 1e-15);
  }
}

TEST(GapMeasurement, QuantisesRotorAnglesTo12Bits) {
  const io::FlightLog truth = truth_log(1.0);
  const io::FlightLog m = measure(truth, MeasurementNoise{}, 8);
  const double lsb = 2 * M_PI / 4096;
  std::set<long> codes;
  for (const char* c : {"rotor_angle1", "rotor_angle2"})
    for (std::size_t r = 0; r < m.rows(); ++r) {
      const double v = m.column(c)[r], x = truth.column(c)[r];
      const double code = v / lsb;
      EXPECT_NEAR(code, std::round(code), 1e-9) << c << " row " << r;
      EXPECT_LE(v, x + 1e-12) << c << " row " << r;
      EXPECT_GT(v, x - lsb) << c << " row " << r;
      EXPECT_GE(v, 0.0);
      EXPECT_LT(v, 2 * M_PI);
      codes.insert(std::lround(code));
    }
  EXPECT_GT(codes.size(), 100u);
  MeasurementNoise coarse;
  coarse.encoder_bits = 8;
  const io::FlightLog m8 = measure(truth, coarse, 8);
  const double lsb8 = 2 * M_PI / 256;
  for (std::size_t r = 0; r < m8.rows(); ++r) {
    const double code = m8.column("rotor_angle1")[r] / lsb8;
    EXPECT_NEAR(code, std::round(code), 1e-9);
  }
}

TEST(GapMeasurement, DeterministicForASeedAndDifferentBetweenSeeds) {
  const io::FlightLog truth = truth_log(1.0);
  const io::FlightLog a = measure(truth, MeasurementNoise{}, 42);
  const io::FlightLog b = measure(truth, MeasurementNoise{}, 42);
  const io::FlightLog c = measure(truth, MeasurementNoise{}, 43);
  ASSERT_EQ(a.columns, b.columns);
  for (std::size_t k = 0; k < a.columns.size(); ++k)
    for (std::size_t r = 0; r < a.rows(); ++r)
      ASSERT_TRUE(same_bits(a.data[k][r], b.data[k][r])) << a.columns[k] << " row " << r;
  for (const char* name : {"pos_x", "quat_w", "vel_y", "battery_v", "battery_a"}) {
    int differ = 0;
    for (std::size_t r = 0; r < a.rows(); ++r) differ += a.column(name)[r] != c.column(name)[r];
    EXPECT_GT(differ, static_cast<int>(a.rows()) / 2) << name;
  }
}

TEST(GapMeasurement, WrittenLogReadsBackBitExact) {
  ScratchDir dir("gap_measurement_rt");
  const io::FlightLog m = measure(truth_log(1.0), MeasurementNoise{}, 9);
  const auto path = dir.path / "sub" / "log.csv";
  std::filesystem::create_directories(path.parent_path());
  write_measured_log(path, m);
  const io::FlightLog back = io::read_flight_log(path, measured_columns());
  ASSERT_EQ(back.columns, m.columns);
  ASSERT_EQ(back.rows(), m.rows());
  for (std::size_t k = 0; k < m.columns.size(); ++k)
    for (std::size_t r = 0; r < m.rows(); ++r)
      ASSERT_TRUE(same_bits(back.data[k][r], m.data[k][r]))
          << m.columns[k] << " row " << r << ": " << m.data[k][r] << " read back as " << back.data[k][r];
  // Awkward values too: tiny, huge, negative, one third.
  io::FlightLog odd;
  odd.columns = {"t", "x"};
  odd.data = {{0.0, 1.0 / 3, 2.0}, {-1e-300, 6.02214076e23, -0.1}};
  write_measured_log(dir.path / "odd.csv", odd);
  const io::FlightLog odd_back = io::read_flight_log(dir.path / "odd.csv", {"t", "x"});
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t r = 0; r < 3; ++r) EXPECT_TRUE(same_bits(odd_back.data[k][r], odd.data[k][r])) << k << "," << r;
}

}  // namespace
}  // namespace hongsim::gap
