#include "physics/rotor_geometry.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/model.h"

namespace hongsim {

std::vector<RotorRef> find_rotors(const mjModel* m) {
  std::vector<RotorRef> rotors;
  for (int i = 1; optional_id(m, mjOBJ_BODY, "rotor" + std::to_string(i) + "_hub") >= 0; ++i) {
    const std::string p = "rotor" + std::to_string(i);
    RotorRef r{};
    r.index = i;
    r.hub_body = require_id(m, mjOBJ_BODY, p + "_hub");
    r.parent_body = m->body_parentid[r.hub_body];
    const int spin = require_id(m, mjOBJ_JOINT, p + "_spin");
    if (m->jnt_type[spin] != mjJNT_HINGE || m->jnt_bodyid[spin] != r.hub_body)
      throw std::runtime_error(p + "_spin must be a hinge of " + p + "_hub");
    const double* axis = m->jnt_axis + 3 * spin;
    if (std::fabs(std::fabs(axis[2]) - 1.0) > 1e-9)
      throw std::runtime_error(p + "_spin axis must be hub z (0 0 +-1): the hub frame z is the thrust axis");
    r.spin_sign = axis[2] > 0 ? 1.0 : -1.0;
    r.spin_qpos = m->jnt_qposadr[spin];
    r.spin_dof = m->jnt_dofadr[spin];
    r.motor_actuator = require_id(m, mjOBJ_ACTUATOR, p + "_motor");
    mju_quat2Mat(r.R_PR, m->body_quat + 4 * r.hub_body);
    mju_copy3(r.p_PR, m->body_pos + 3 * r.hub_body);
    // The quasi_steady rotor's model (sim/quasi_steady_model.h) has no blade bodies.
    r.has_blades = optional_id(m, mjOBJ_BODY, p + "_blade1") >= 0;
    for (int k = 0; k < 2 && !r.has_blades; ++k) r.blades[k] = {-1, -1, -1};
    for (int k = 0; k < 2 && r.has_blades; ++k) {
      const std::string b = p + "_blade" + std::to_string(k + 1);
      BladeRef& blade = r.blades[k];
      blade.body = require_id(m, mjOBJ_BODY, b);
      if (m->body_parentid[blade.body] != r.hub_body)
        throw std::runtime_error(b + " must be a child of " + p + "_hub");
      const int hinge = require_id(m, mjOBJ_JOINT, b + "_hinge");
      blade.hinge_qpos = m->jnt_qposadr[hinge];
      blade.hinge_dof = m->jnt_dofadr[hinge];
      const double* pos = m->body_pos + 3 * blade.body;
      const double offset = std::sqrt(pos[0] * pos[0] + pos[1] * pos[1]);
      if (k == 0) r.hinge_offset_m = offset;
      if (std::fabs(offset - r.hinge_offset_m) > 1e-9)
        throw std::runtime_error(p + ": the two blades have different hinge offsets");
    }
    rotors.push_back(r);
  }
  return rotors;
}

void rotor_frame_W(const mjData* d, const RotorRef& r, double R_WR[9], double p_WR[3]) {
  const double* R_WP = d->xmat + 9 * r.parent_body;
  mju_mulMatMat(R_WR, R_WP, r.R_PR, 3, 3, 3);
  mju_rotVecMat(p_WR, r.p_PR, R_WP);
  mju_addTo3(p_WR, d->xpos + 3 * r.parent_body);
}

void body_point_velocity_W(const mjModel* m, const mjData* d, int body, const double p_W[3],
                           double v_W[3], double w_W[3]) {
  // cvel is the spatial velocity [w; v] at the subtree centre of mass of the body's root.
  const double* cvel = d->cvel + 6 * body;
  const double* c = d->subtree_com + 3 * m->body_rootid[body];
  double r[3], wxr[3];
  mju_sub3(r, p_W, c);
  mju_cross(wxr, cvel, r);
  mju_add3(v_W, cvel + 3, wxr);
  mju_copy3(w_W, cvel);
}

}  // namespace hongsim
