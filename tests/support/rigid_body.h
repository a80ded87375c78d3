#pragma once
// A rigid body with Hong He's inertia, for controller tests without MuJoCo: the plant the
// attitude and rate loops are closed around.
#include <Eigen/Dense>

namespace hongsim::testing_support {

// Hong He's body inertia from the MuJoCo model (body axes, about the centre of mass).
inline Eigen::Matrix3d hong_he_inertia() { return Eigen::Vector3d(0.1255, 0.0505, 0.0790).asDiagonal(); }

struct RigidBody {
  Eigen::Matrix3d I;
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d w_B = Eigen::Vector3d::Zero();
  // Semi-implicit Euler: rate first, then attitude with the new rate.
  void step(const Eigen::Vector3d& tau_B, double dt) {
    w_B += I.ldlt().solve(tau_B - w_B.cross(I * w_B)) * dt;
    const Eigen::Vector3d th = w_B * dt;
    const double a = th.norm();
    if (a > 0.0) q_NB = (q_NB * Eigen::Quaterniond(Eigen::AngleAxisd(a, th / a))).normalized();
  }
};

}  // namespace hongsim::testing_support
