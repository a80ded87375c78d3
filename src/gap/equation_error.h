#pragma once
// Equation error along the measured trajectory (issue 12 §3.1; SIDPAC, Morelli & Klein ch. 5):
// the airframe is driven kinematically along the logged mocap pose, the rotors and servos run
// on the logged mixer commands, and what the model's forces and moments would make the IMU read
// is compared with what the IMU read. No closed loop, so an effect that makes the flight
// oscillate (esc_lag) still leaves a plain residual where it acts.
//
// Channels (residual = measured - model), each a window mean over [t - w/2, t + w/2]:
//   eq_acc_*   specific force at the IMU, IMU axes (m/s^2). Measured: mean over the window of
//              the log's acc linearly interpolated between its samples (at the rows' times minus
//              imu_row_age_s). Model: mean of the model's accelerometer (noise-free) over every
//              physics step in the window.
//   eq_alpha_* body angular acceleration, IMU axes (rad/s^2). Measured: (gyro(t + w/2) -
//              gyro(t - w/2)) / w, the gyro interpolated in the log. Model: mean of the free
//              joint's qacc[3..5] (body axes in MuJoCo's free joint) over every step, i.e.
//              the same difference of the rate the model's moments would have produced.
//   eq_gyro_*  gyro minus the rate the mocap attitude implies, IMU axes (rad/s). Measured: the
//              window mean as for eq_acc. Model: the model's gyro (noise-free, plus
//              imu.gyro_bias_rad_s) minus the same mocap rate: the offset itself.
// The model side is averaged over every physics step, not sampled at the log's rows: sampled,
// it would carry the once-per-rev vibration aliased with the model's own rotor phase, which
// moves with any parameter, and finite differences in the overlay would be noise. The
// measured side then carries its aliasing alone (noise of the same size either way).
//
// The pose: mocap samples are the rows where the held pose changes; each sample gets a local
// quadratic least-squares fit (Savitzky-Golay on the sample times) over +-mocap_half_width_s
// for its value and rate, and a cubic Hermite spline joins them, so position, velocity,
// attitude and body rate are smooth and consistent with each other. The linear velocity is the
// spline's (the logged EKF velocity is noisier), the body rate the attitude's derivative (never
// the gyro: that is what eq_gyro compares).
//
// The rotors: the log's C, A, phi (interpolated between rows; a row holds the mixer tick
// command_row_lag_s before it) go through the SEA cyclic law U = C + A cos(theta - phi +
// s gamma0) at the mixer rate (1 kHz), theta from the model's own AS5600 encoders and the
// flight software's angle estimator, so encoder.* in the overlay act as on the aircraft;
// gamma0 from the scenario's mixer configuration. Servos get the logged servo_cmd.
// Start: a pre-roll holding the first pose with the rotors spun up to the logged speed on the
// first commands; windows before preroll + settle_s, windows leaving the log and windows with
// a contact between the airframe and anything else are NaN (model side; the measured side is
// NaN only where the window leaves the log).
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "gap/channels.h"
#include "io/flight_log.h"
#include "sim/model_overlay.h"
#include "sim/scenario.h"

namespace hongsim::gap {

// eq_acc_x/y/z, eq_alpha_x/y/z, eq_gyro_x/y/z, in this order.
const std::vector<ChannelInfo>& equation_error_channels();

struct EquationErrorOptions {
  double window_s = 0.04;             // w
  double mocap_half_width_s = 0.05;   // local fit half-width (+-5 samples at 100 Hz)
  double preroll_s = 0.5;             // hubs, hinges, inflow and motors settle on the first pose
  double settle_s = 0.05;             // after the pre-roll: the step to the logged velocity
  double command_row_lag_s = 1e-3;    // the simulator logs after the step; the tick at a row's
                                      // time runs in the next step: a row holds the tick before
  double imu_row_age_s = 1e-3;        // likewise the IMU sample a row holds is the 1 kHz tick
                                      // before it; on both sides a misalignment reads as a
                                      // command delay (0 for logs with the samples' own times)
  double mixer_rate_hz = 1000;
  double imu_quat_B[4] = {1, 0, 0, 0};  // IMU axes in body axes (w, x, y, z); Hong He: identity
};

// The measured side on `grid` (rows = grid.size(), cols = 9), from the log alone.
Eigen::MatrixXd equation_error_measured(const io::FlightLog& measured, const std::vector<double>& grid,
                                        const EquationErrorOptions& options = {});

// The model side: the scenario's model (scenario overlays + scenario.effects, `extra` merged on
// top, fans, steady wind, as FlightRig builds it), driven as above. Deterministic: same inputs,
// bit-identical output. `seed` is for stochastic effects; none of the driven model's parts
// draws noise today (its sensors are noise-free). Throws std::runtime_error on divergence
// (MujocoWarning, or a non-finite acceleration) and on a log without the needed columns.
Eigen::MatrixXd equation_error_model(const Scenario& scenario, const EffectOverlay& extra,
                                     const io::FlightLog& measured, const std::vector<double>& grid,
                                     std::uint64_t seed, const EquationErrorOptions& options = {});

}  // namespace hongsim::gap
