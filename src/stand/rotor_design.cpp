#include "stand/rotor_design.h"

#include <cmath>

#include "physics/rotor_geometry.h"
#include "sim/model.h"

namespace hongsim {
namespace {
constexpr double kDeg = M_PI / 180;
}

void apply_rotor_design(mjModel* m, const RotorDesign& d) {
  for (const RotorRef& r : find_rotors(m)) {
    for (const BladeRef& b : r.blades) {
      m->body_mass[b.body] *= d.blade_mass_scale;
      for (int i = 0; i < 3; ++i) m->body_inertia[3 * b.body + i] *= d.blade_mass_scale * d.blade_inertia_scale;
      if (d.hinge_offset_m > 0) m->body_pos[3 * b.body] = std::copysign(d.hinge_offset_m, m->body_pos[3 * b.body]);
      m->dof_damping[b.hinge_dof] *= d.hinge_damping_scale;
      if (d.stop_deg > 0) {
        const int j = m->dof_jntid[b.hinge_dof];
        m->jnt_range[2 * j] = -d.stop_deg * kDeg;
        m->jnt_range[2 * j + 1] = d.stop_deg * kDeg;
      }
    }
    m->dof_armature[r.spin_dof] *= d.bell_inertia_scale;
    for (int i = 0; i < 3; ++i) m->body_inertia[3 * r.hub_body + i] *= d.hub_inertia_scale;
  }
  if (d.skew_deg != 45) set_hinge_skew(m, d.skew_deg);
  DataPtr data(mj_makeData(m));
  mj_setConst(m, data.get());
}

void lock_blade_hinges(mjModel* m) {
  for (const RotorRef& r : find_rotors(m))
    for (const BladeRef& b : r.blades) {
      const int j = m->dof_jntid[b.hinge_dof];
      m->jnt_limited[j] = 1;
      m->jnt_range[2 * j] = m->jnt_range[2 * j + 1] = 0;
    }
}

void set_hinge_skew(mjModel* m, double skew_deg) {
  const double s = std::sin(skew_deg * kDeg), c = std::cos(skew_deg * kDeg);
  for (const RotorRef& r : find_rotors(m))
    for (int k = 0; k < 2; ++k) {
      double* axis = m->jnt_axis + 3 * m->dof_jntid[r.blades[k].hinge_dof];
      axis[0] = s;
      axis[1] = 0;
      axis[2] = k == 0 ? -c : c;
    }
  DataPtr d(mj_makeData(m));
  mj_setConst(m, d.get());
}

}  // namespace hongsim
