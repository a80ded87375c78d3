#pragma once
// Body wrenches (xfrc_applied layout: force, torque at the body's centre of mass) to
// generalized forces, qfrc += J^T w, by passing each subtree's resultant down the
// kinematic tree once. MuJoCo's own accumulation calls mj_applyFT per loaded body, each
// building a full Jacobian row set; Hong He loads 7 bodies per step (blades, elevons,
// airframe), which cost ~1 us of its ~10 us step. Here a hinge or slide dof costs a dot
// product; only the root's free joint (or any ball/free joint) goes through mj_applyFT,
// with its subtree's resultant. Same result to rounding (tests/wrench_fold_test.cpp).
#include <mujoco/mujoco.h>

#include <vector>

namespace hongsim {

class WrenchFold {
 public:
  explicit WrenchFold(const mjModel* m);
  // qfrc[nv] += J^T xfrc for every body; needs the kinematics of d (xipos, xanchor, xaxis).
  void apply(const mjModel* m, mjData* d, const double* xfrc, double* qfrc);

 private:
  std::vector<double> subtree_;  // per body: resultant force, torque about the world origin
  std::vector<char> via_apply_ft_;  // the body has a ball or free joint
};

}  // namespace hongsim
