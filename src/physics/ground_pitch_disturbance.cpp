#include "physics/ground_pitch_disturbance.h"

#include <cmath>
#include <string>

#include "physics/rotor_aero.h"
#include "physics/servo_effect.h"
#include "sim/model.h"
#include "sim/params.h"

namespace hongsim {

GroundPitchDisturbance::GroundPitchDisturbance(const mjModel* m, StateLayout& layout,
                                               const RotorAero* rotors)
    : ground_(m),
      rotors_(rotors),
      airframe_body_(require_id(m, mjOBJ_BODY, "airframe")),
      on_(effect_enabled(m, "ground_pitch_disturbance")),
      moment_coeff_(param(m, "ground_pitch_disturbance.moment_coeff")),
      stiffness_coeff_(param(m, "ground_pitch_disturbance.stiffness_coeff")),
      h0_(param(m, "ground_pitch_disturbance.h0")) {
  for (const ElevonRef& e : find_elevons(m)) {
    const int body = require_id(m, mjOBJ_BODY, "elevon" + std::to_string(e.index));
    elevon_bodies_.push_back(body);
    elevon_chords_.push_back(has_param(m, "wing_aero.elevon.chord") ? param(m, "wing_aero.elevon.chord") : 0.0);
  }
  slot_ = layout.reserve("ground_pitch_disturbance", 1);
}

void GroundPitchDisturbance::reset(const mjModel*, mjData* d) const { d->userdata[slot_] = 0; }

void GroundPitchDisturbance::step(const mjModel* m, mjData* d, const StepContext&) const {
  d->userdata[slot_] = 0;
  if (!on_ || !rotors_ || elevon_bodies_.empty()) return;
  const double* R = d->xmat + 9 * airframe_body_;
  // Slipstream direction: body +z (the rotors thrust along body -z).
  const double dir[3] = {R[2], R[5], R[8]};
  double h_sum = 0;
  for (std::size_t j = 0; j < elevon_bodies_.size(); ++j) {
    const double* Re = d->xmat + 9 * elevon_bodies_[j];
    const double* p = d->xpos + 3 * elevon_bodies_[j];
    const double c = elevon_chords_[j];
    const double te[3] = {p[0] + c * Re[2], p[1] + c * Re[5], p[2] + c * Re[8]};
    const double h = ground_.distance(m, d, te, dir);
    if (h < 0) return;  // no ground below: no disturbance
    h_sum += h;
  }
  const double diameter = 2 * rotors_->radius();
  const double h_over_d = h_sum / elevon_bodies_.size() / diameter;
  double thrust = 0;
  for (std::size_t i = 0; i < rotors_->rotors().size(); ++i)
    thrust += rotors_->telemetry(d, static_cast<int>(i))[RotorAeroTelemetry::kThrust];
  // World up in the body frame is (sin theta, 0, -cos theta) for a pitch theta about body y.
  const double up_B[3] = {R[6], R[7], R[8]};
  const double theta = std::atan2(up_B[0], -up_B[2]);
  const double tau_y = thrust * diameter * (moment_coeff_ + stiffness_coeff_ * theta) * std::exp(-h_over_d / h0_);
  d->userdata[slot_] = tau_y;
  double* xfrc = d->xfrc_applied + 6 * airframe_body_ + 3;
  xfrc[0] += tau_y * R[1];
  xfrc[1] += tau_y * R[4];
  xfrc[2] += tau_y * R[7];
}

}  // namespace hongsim
