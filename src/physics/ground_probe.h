#pragma once
// Distance from a point on the aircraft to the solid surface beneath it (floor, pedestal):
// a ray against the world body's colliding geoms only (contype or conaffinity nonzero), so
// the aircraft's own geoms and purely visual scene geoms are never hit. Used by the
// near-ground aerodynamic effects (elevon_ground_effect, ground_pitch_disturbance).
#include <mujoco/mujoco.h>

#include <vector>

namespace hongsim {

class GroundProbe {
 public:
  explicit GroundProbe(const mjModel* m);
  // Distance along the unit vector dir_W from p_W to the nearest solid world geom, or -1 if
  // the ray hits none. Allocation-free.
  double distance(const mjModel* m, const mjData* d, const double p_W[3], const double dir_W[3]) const;
  int n_geoms() const { return static_cast<int>(geoms_.size()); }

 private:
  std::vector<int> geoms_;
};

}  // namespace hongsim
