#include "physics/ground_probe.h"

namespace hongsim {

GroundProbe::GroundProbe(const mjModel* m) {
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_bodyid[g] == 0 && (m->geom_contype[g] || m->geom_conaffinity[g])) geoms_.push_back(g);
}

double GroundProbe::distance(const mjModel* m, const mjData* d, const double p_W[3],
                             const double dir_W[3]) const {
  double best = -1;
  for (int g : geoms_) {
    const double x = mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g, p_W,
                                 dir_W, m->geom_type[g]);
    if (x >= 0 && (best < 0 || x < best)) best = x;
  }
  return best;
}

}  // namespace hongsim
