#include "sim/wrench_fold.h"

#include <algorithm>

namespace hongsim {

WrenchFold::WrenchFold(const mjModel* m) : subtree_(6 * m->nbody, 0.0), via_apply_ft_(m->nbody, 0) {
  for (int b = 1; b < m->nbody; ++b)
    for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b]; ++j)
      if (m->jnt_type[j] == mjJNT_FREE || m->jnt_type[j] == mjJNT_BALL) via_apply_ft_[b] = 1;
}

void WrenchFold::apply(const mjModel* m, mjData* d, const double* xfrc, double* qfrc) {
  // Each body's own wrench, moved to the world origin: tau_O = tau + x_com x f.
  for (int b = 0; b < m->nbody; ++b) {
    const double* w = xfrc + 6 * b;
    double* s = subtree_.data() + 6 * b;
    double moment[3];
    mju_cross(moment, d->xipos + 3 * b, w);
    for (int i = 0; i < 3; ++i) {
      s[i] = w[i];
      s[3 + i] = w[3 + i] + moment[i];
    }
  }
  // Children have larger ids than their parents: one backward pass sees every subtree whole.
  for (int b = m->nbody - 1; b > 0; --b) {
    double* s = subtree_.data() + 6 * b;
    if (std::all_of(s, s + 6, [](double x) { return x == 0.0; })) continue;
    if (via_apply_ft_[b]) {
      // mj_applyFT covers this body's joints and all its ancestors': nothing is passed on.
      double point_torque[3], moment[3];
      const double* p = d->xipos + 3 * b;
      mju_cross(moment, p, s);
      mju_sub3(point_torque, s + 3, moment);
      mj_applyFT(m, d, s, point_torque, p, b, qfrc);
      continue;
    }
    for (int j = m->body_jntadr[b]; j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      const double* axis = d->xaxis + 3 * j;
      const int dof = m->jnt_dofadr[j];
      if (m->jnt_type[j] == mjJNT_SLIDE) {
        qfrc[dof] += mju_dot3(axis, s);
      } else {  // hinge: torque of the subtree about the joint's anchor
        double moment[3];
        mju_cross(moment, d->xanchor + 3 * j, s);
        qfrc[dof] += axis[0] * (s[3] - moment[0]) + axis[1] * (s[4] - moment[1]) + axis[2] * (s[5] - moment[2]);
      }
    }
    const int parent = m->body_parentid[b];
    if (parent > 0) {
      double* sp = subtree_.data() + 6 * parent;
      for (int i = 0; i < 6; ++i) sp[i] += s[i];
    }
  }
}

}  // namespace hongsim
