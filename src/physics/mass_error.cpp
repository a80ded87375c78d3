#include "physics/mass_error.h"

#include "sim/model.h"
#include "sim/params.h"

namespace hongsim {

double mass_error_kg(const mjModel* m) {
  return has_param(m, "mass_error.delta_kg") ? param(m, "mass_error.delta_kg") : 0.0;
}

bool apply_mass_error(mjModel* m) {
  const double delta = mass_error_kg(m);
  if (delta == 0.0) return false;
  const int body = require_id(m, mjOBJ_BODY, "airframe");
  // Centre of mass of the airframe's subtree at qpos0 (world frame), from the body masses as
  // they are now (com_offset already applied).
  DataPtr d(mj_makeData(m));
  mj_kinematics(m, d.get());
  double c_W[3] = {0, 0, 0}, mass = 0;
  for (int b = 1; b < m->nbody; ++b) {
    int a = b;
    while (a != 0 && a != body) a = m->body_parentid[a];
    if (a != body) continue;
    mju_addToScl3(c_W, d->xipos + 3 * b, m->body_mass[b]);
    mass += m->body_mass[b];
  }
  mju_scl3(c_W, c_W, 1.0 / mass);
  // ... in the airframe body frame.
  double r_W[3], c_B[3];
  mju_sub3(r_W, c_W, d->xpos + 3 * body);
  mju_mulMatTVec(c_B, d->xmat + 9 * body, r_W, 3, 3);
  // Combine the body with the point mass at c_B.
  double* ipos = m->body_ipos + 3 * body;
  const double m_body = m->body_mass[body];
  for (int i = 0; i < 3; ++i) ipos[i] = (m_body * ipos[i] + delta * c_B[i]) / (m_body + delta);
  m->body_mass[body] = m_body + delta;
  return true;
}

}  // namespace hongsim
