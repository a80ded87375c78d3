#include "sim/hold_weld.h"

#include "sim/model.h"

namespace hongsim {

void hold_airframe(mjModel* m, mjData* d, const double p_W[3], const double q_WB[4]) {
  const int weld = require_id(m, mjOBJ_EQUALITY, "hold");
  const int body = require_id(m, mjOBJ_BODY, "airframe");
  const int qadr = m->jnt_qposadr[m->body_jntadr[body]];
  mju_copy3(d->qpos + qadr, p_W);
  mju_copy4(d->qpos + qadr + 3, q_WB);
  mju_zero(d->qvel + m->jnt_dofadr[m->body_jntadr[body]], 6);
  set_hold_target(m, p_W, q_WB);
  m->eq_active[weld] = 1;
  mj_forward(m, d);
}

void set_hold_target(mjModel* m, const double p_W[3], const double q_WB[4]) {
  const int weld = require_id(m, mjOBJ_EQUALITY, "hold");
  // Weld data: anchor(3), relpos(3) = world origin in the body frame, relquat(4) = body-to-
  // world rotation inverse, torquescale. body2 is the world.
  double q_BW[4], p_B[3], neg[3] = {-p_W[0], -p_W[1], -p_W[2]};
  mju_negQuat(q_BW, q_WB);
  mju_rotVecQuat(p_B, neg, q_BW);
  double* data = m->eq_data + mjNEQDATA * weld;
  mju_zero3(data);
  mju_copy3(data + 3, p_B);
  mju_copy4(data + 6, q_BW);
}

void release_airframe(mjModel* m) { m->eq_active[require_id(m, mjOBJ_EQUALITY, "hold")] = 0; }

}  // namespace hongsim
