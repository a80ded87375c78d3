#pragma once
// Frames. MuJoCo's world W is ENU-like (z up); the flight software works in PX4's frames:
// world N = north-east-down, body B = the paper's body frame, which in hover (tail down) is
// front-right-down: x normal to the wing, y along the span, z towards the tail.
//   p_N = C_NW p_W with C_NW = [[0,1,0],[1,0,0],[0,0,-1]] (an involution: C_WN = C_NW).
// roll/pitch/yaw are the ZYX Euler angles of R_NB (the paper's convention, defined in
// multirotor mode). Names carry their frames (Drake style): R_NB rotates B vectors into N.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace hongsim::frames {

inline Eigen::Vector3d ned_from_world(const Eigen::Vector3d& v_W) { return {v_W.y(), v_W.x(), -v_W.z()}; }
inline Eigen::Vector3d world_from_ned(const Eigen::Vector3d& v_N) { return {v_N.y(), v_N.x(), -v_N.z()}; }

inline Eigen::Matrix3d C_NW() {
  Eigen::Matrix3d c;
  c << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  return c;
}

// Body attitude in NED from MuJoCo's body->world quaternion (w, x, y, z).
inline Eigen::Quaterniond q_NB_from_world(const double q_WB[4]) {
  const Eigen::Quaterniond q(q_WB[0], q_WB[1], q_WB[2], q_WB[3]);
  Eigen::Quaterniond q_NB(C_NW() * q.toRotationMatrix());
  return q_NB.normalized();
}

inline Eigen::Quaterniond q_WB_from_ned(const Eigen::Quaterniond& q_NB) {
  return Eigen::Quaterniond(C_NW() * q_NB.toRotationMatrix()).normalized();
}

// ZYX Euler angles (roll, pitch, yaw) of R_NB, as PX4's matrix::Eulerf.
inline Eigen::Vector3d euler_rpy(const Eigen::Quaterniond& q_NB) {
  const Eigen::Matrix3d R = q_NB.toRotationMatrix();
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

inline Eigen::Quaterniond quat_from_rpy(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

}  // namespace hongsim::frames
