#include "physics/blade_mass_imbalance.h"

#include <stdexcept>

#include "physics/rotor_geometry.h"
#include "sim/params.h"

namespace hongsim {

bool apply_blade_mass_imbalance(mjModel* m) {
  if (!has_param(m, "blade_mass_imbalance.delta_kg")) return false;
  const double delta = param(m, "blade_mass_imbalance.delta_kg");
  if (delta == 0.0) return false;
  const RotorRef rotor1 = find_rotors(m).at(0);
  if (!rotor1.has_blades)
    throw std::runtime_error("blade_mass_imbalance.delta_kg: the quasi_steady rotor has no blades to unbalance "
                             "(use rotor_model: blade_resolved)");
  m->body_mass[rotor1.blades[0].body] += delta;
  return true;
}

}  // namespace hongsim
