#include "physics/com_offset.h"

#include <vector>

#include "sim/model.h"
#include "sim/params.h"

namespace hongsim {

bool apply_com_offset(mjModel* m) {
  if (!has_effect_params(m, "com_offset") || !effect_enabled(m, "com_offset")) return false;
  const std::vector<double> offset_B = param_vector(m, "com_offset.offset_B_m");
  const int body = require_id(m, mjOBJ_BODY, "airframe");
  for (int i = 0; i < 3; ++i) m->body_ipos[3 * body + i] += offset_B.at(i);
  return true;
}

}  // namespace hongsim
