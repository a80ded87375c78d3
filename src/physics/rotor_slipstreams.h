#pragma once
// The rotors' slipstreams in the current step (physics/propwash.h builds one tube), and what a
// spanwise strip of the airframe sees of them: shared by wing_aero and body_aero, so both take
// the same flow from the same rotor state.
#include <mujoco/mujoco.h>

#include <array>

#include "physics/propwash.h"
#include "sim/environment.h"

namespace hongsim {

class RotorAero;

struct RotorSlipstreams {
  static constexpr int kMaxRotors = 4;
  std::array<SlipstreamTube, kMaxRotors> tubes;
  int count = 0;

  // A strip centred at p_W spanning width_m along span_W: the fraction inside any slipstream
  // (at most 1) and the velocity added there (the tubes rarely overlap; where they do, their
  // increments are averaged with their fractions as weights).
  SlipstreamSample sample(const PropwashParams& p, const double p_W[3], const double span_W[3], double width_m,
                          bool with_swirl) const;
};

// Tubes of every rotor of `rotors` (none if it is null or propwash is off). wing_normal_W: the
// main wing's normal (x of the airframe body), excluded from the wake skew.
RotorSlipstreams current_slipstreams(const mjModel* m, const mjData* d, const RotorAero* rotors,
                                     const PropwashParams& p, const WindField& wind, const double wing_normal_W[3],
                                     double rho);

}  // namespace hongsim
