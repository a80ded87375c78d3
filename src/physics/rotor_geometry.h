#pragma once
// Finds the swashplateless rotors in a model by the naming convention of mjcf/rotor.xml:
// body rotor{i}_hub on joint rotor{i}_spin, blades rotor{i}_blade{1,2} on
// rotor{i}_blade{k}_hinge, motor actuator rotor{i}_motor, i = 1, 2, ... The blades are
// optional (the quasi_steady rotor has none).
#include <mujoco/mujoco.h>

#include <vector>

namespace hongsim {

struct BladeRef {
  int body;
  int hinge_qpos, hinge_dof;
};

struct RotorRef {
  int index;          // 1-based, as in the MJCF names
  int hub_body, parent_body;
  int spin_qpos, spin_dof;
  int motor_actuator;
  // +1: the spin joint axis is +hub z, so the rotor (driven towards positive joint
  // velocity) turns counter-clockwise seen from the thrust side; -1: clockwise.
  double spin_sign;
  bool has_blades;     // false in the quasi_steady rotor's model: blades[] are -1, offset 0
  double hinge_offset_m;
  double R_PR[9];     // rotor frame (hub at spin angle 0) in the parent body frame
  double p_PR[3];
  BladeRef blades[2];
};

std::vector<RotorRef> find_rotors(const mjModel* m);

// Rotor frame in the world: rotation R_WR (row-major 3x3) and hub origin p_WR.
void rotor_frame_W(const mjData* d, const RotorRef& r, double R_WR[9], double p_WR[3]);

// Velocity of the world point p_W moving with body b: linear part only (world frame),
// and the body's angular velocity w_W.
void body_point_velocity_W(const mjModel* m, const mjData* d, int body, const double p_W[3],
                           double v_W[3], double w_W[3]);

}  // namespace hongsim
