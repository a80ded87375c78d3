#pragma once
// Effect "ground_pitch_disturbance" (an order-of-magnitude estimate; see mjcf/airframe_aero.xml).
// Standing on its gear, the aircraft's slipstreams hit the floor 5 cm below the elevons and
// spread as wall jets, with a fountain between the two rotors rising against the fuselage
// (the jet-VTOL "suck-down"/fountain flows, e.g. Kuhn 1959, NASA Memo 1-4-59L). Any fore-aft
// (body x) asymmetry of that impingement - the payload on one face of the pod, a tilt of the
// aircraft on its gear - turns into a pitching moment that only exists near the ground:
//     tau_y = T D (moment_coeff + stiffness_coeff theta) exp(-(h/D) / h0),
// T = total rotor thrust, D = prop diameter, theta = pitch of the thrust axis from the
// ground normal (about body y), h = mean elevon trailing-edge height along the slipstream.
// Neither coefficient is measured; their estimates are in mjcf/airframe_aero.xml.
#include <vector>

#include "physics/ground_probe.h"
#include "sim/effect.h"
#include "sim/state_layout.h"

namespace hongsim {

class RotorAero;

class GroundPitchDisturbance final : public Effect {
 public:
  GroundPitchDisturbance(const mjModel* m, StateLayout& layout, const RotorAero* rotors);
  std::string_view name() const override { return "ground_pitch_disturbance"; }
  void reset(const mjModel* m, mjData* d) const override;
  void step(const mjModel* m, mjData* d, const StepContext& ctx) const override;
  // The moment applied in the last step, N m about body y.
  double moment(const mjData* d) const { return d->userdata[slot_]; }

 private:
  GroundProbe ground_;
  const RotorAero* rotors_;
  std::vector<int> elevon_bodies_;
  std::vector<double> elevon_chords_;
  int airframe_body_;
  bool on_;
  double moment_coeff_, stiffness_coeff_, h0_;
  int slot_;
};

}  // namespace hongsim
