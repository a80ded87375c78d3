#pragma once
// Small geometric helpers of PX4's ControlMath / matrix library, in double precision and in
// the flight software's frames (src/fsw/frames.h): world N = NED, body B = FRD in hover, so
// thrust acts along -z_B and z_B = R_NB e_z is the body z axis in N.
#include <Eigen/Dense>

#include <cmath>

namespace hongsim::control {

constexpr double kOneG = 9.80665;  // PX4's CONSTANTS_ONE_G [m/s^2]

// Maps normalised collective thrust (fraction of maximum thrust, PX4's thrust setpoint) to
// Newtons: hover thrust MPC_THR_HOVER balances the weight, f = m g T / T_hover.
struct ThrustScale {
  double mass_kg = 1.0;
  double gravity = kOneG;
  double thr_hover = 0.5;
  double newtons(double thrust_norm) const { return mass_kg * gravity * thrust_norm / thr_hover; }
  double normalised(double thrust_N) const { return thrust_N * thr_hover / (mass_kg * gravity); }
};

// Wraps an angle to (-pi, pi].
inline double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

// The quaternion with non-negative real part (PX4 Quaternion::canonical()).
inline Eigen::Quaterniond canonical(const Eigen::Quaterniond& q) {
  const bool flip = q.w() < 0.0 || (q.w() == 0.0 && (q.x() < 0.0 || (q.x() == 0.0 && (q.y() < 0.0 || (q.y() == 0.0 && q.z() < 0.0)))));
  return flip ? Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z()) : q;
}

// Shortest rotation taking direction src to direction dst (PX4 Quaternion(src, dst)),
// including PX4's choice of axis for antiparallel vectors.
Eigen::Quaterniond quat_from_two_vectors(const Eigen::Vector3d& src, const Eigen::Vector3d& dst);

// Limits the angle between unit vector body_unit and unit vector world_unit to max_angle
// (rad), keeping its direction of tilt (PX4 ControlMath::limitTilt).
Eigen::Vector3d limit_tilt(const Eigen::Vector3d& body_unit, const Eigen::Vector3d& world_unit, double max_angle);

// Attitude q_NB whose body z axis is body_z_N (normalised here; zero -> level) and whose
// heading is yaw (PX4 ControlMath::bodyzToAttitude): x_B is perpendicular to the horizontal
// direction yaw + pi/2, so the ZYX yaw of the result is `yaw` whenever z_B points down.
Eigen::Quaterniond bodyz_to_attitude(Eigen::Vector3d body_z_N, double yaw);

// v0 + v1 with magnitude at most max, giving v0 priority (PX4 ControlMath::constrainXY).
Eigen::Vector2d constrain_xy(const Eigen::Vector2d& v0, const Eigen::Vector2d& v1, double max);

// PX4 ControlMath::addIfNotNan: a finite addition is added to a finite setpoint; a NaN
// setpoint takes the addition; a NaN addition leaves the setpoint alone.
inline void add_if_not_nan(Eigen::Vector3d& setpoint, const Eigen::Vector3d& addition) {
  for (int i = 0; i < 3; ++i) {
    if (std::isfinite(setpoint(i)) && std::isfinite(addition(i))) setpoint(i) += addition(i);
    else if (!std::isfinite(setpoint(i))) setpoint(i) = addition(i);
  }
}
inline void set_zero_if_nan(Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(v(i))) v(i) = 0.0;
}

}  // namespace hongsim::control
