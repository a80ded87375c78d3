#pragma once
// What a real Hong He records (issue 12 §2): PX4's log (estimated attitude and velocity, IMU,
// setpoints, demands, mixer and actuator commands, battery), the motion-capture pose and the
// AS5600 encoders - never the simulator's internal states. `measure` turns a simulated flight
// log (whose pose columns are the truth) into such a log: the pose sampled by the mocap at its
// rate and held, with its noise; estimated attitude and velocity with the estimator's noise;
// encoder angles quantised; battery ADC noise. Columns no real aircraft records (the elevons'
// hinge angles - a PWM servo has no feedback - and the simulator's diagnostics) are dropped.
// The gap workflow runs its own replays through the same function, so measured and model data
// carry the same kind of noise and the comparison is like for like.
#include <cstdint>
#include <string>
#include <vector>

#include "io/flight_log.h"

namespace hongsim::gap {

struct MeasurementNoise {
  double mocap_rate_hz = 100;      // motion capture (paper: Vicon/OptiTrack-class, 100 Hz)
  double position_sigma_m = 5e-4;  // mocap marker-set position noise, 0.5 mm
  double attitude_sigma_rad = 1.7e-3;  // EKF attitude noise, 0.1 deg per sample
  double velocity_sigma_m_s = 0.01;    // EKF velocity noise
  int encoder_bits = 12;               // AS5600
  double battery_v_sigma = 0.01;       // PX4 power module ADC, V
  double battery_a_sigma = 0.05;       // A
  // rate_*, acc_* from the IMU as the flight software read it (the simulator's imu_gyro_*,
  // imu_acc_*: noise, turn-on residual, uncalibrated gyro offset), as PX4 logs its sensors,
  // instead of MuJoCo's noise-free sensors (false). A gyro offset shows nowhere else. Without
  // those columns in the truth it has no effect.
  bool imu_readings = true;
};

// The columns of a measured flight log: DESIGN §7 minus servo_pos{1,2}.
const std::vector<std::string>& measured_columns();

// Deterministic for a given seed. Requires the DESIGN §7 columns in `truth`.
io::FlightLog measure(const io::FlightLog& truth, const MeasurementNoise& noise, std::uint64_t seed);

// Writes a log with `measured_columns()` (atomically: a complete file or none).
void write_measured_log(const std::filesystem::path& path, const io::FlightLog& log);

}  // namespace hongsim::gap
