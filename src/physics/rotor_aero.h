#pragma once
// The rotors' aerodynamics as the rest of the simulator sees them, whichever rotor model
// computes them: the blade-resolved one (physics/blade_element_rotor.h, the jointed blades)
// or the quasi-steady one (physics/quasi_steady_rotor.h, the paper's mixer model). The
// airframe's aerodynamics (propwash, body, ground pitch disturbance), the logs and the
// benchmarks read the rotors through this interface only.
#include <mujoco/mujoco.h>

#include <vector>

#include "physics/rotor_geometry.h"
#include "sim/effect.h"

namespace hongsim {

// Per-rotor quantities a rotor model publishes in d->userdata every step (for logs, the stand
// and tests), RotorAeroTelemetry::kSize values per rotor.
struct RotorAeroTelemetry {
  static constexpr int kThrust = 0;       // N, along the thrust axis (aerodynamic only)
  static constexpr int kMoment1 = 1;      // 2: thrust first moment, rotor frame, N m
  static constexpr int kShaftTorque = 3;  // N m, aerodynamic torque about the thrust axis
  static constexpr int kInflowV0 = 4;     // m/s, induced velocity at the disc (after ground effect)
  static constexpr int kGroundFactor = 5; // induced-velocity factor from ground effect
  static constexpr int kSize = 8;
};

class RotorAero : public Effect {
 public:
  const std::vector<RotorRef>& rotors() const { return rotors_; }
  double radius() const { return radius_; }
  const double* telemetry(const mjData* d, int rotor) const {
    return d->userdata + telemetry_offset_ + RotorAeroTelemetry::kSize * rotor;
  }

 protected:
  RotorAero(std::vector<RotorRef> rotors, double radius_m) : rotors_(std::move(rotors)), radius_(radius_m) {}
  double* telemetry_out(mjData* d, int rotor) const {
    return d->userdata + telemetry_offset_ + RotorAeroTelemetry::kSize * rotor;
  }

  std::vector<RotorRef> rotors_;
  double radius_;
  int telemetry_offset_ = 0;  // reserved by the derived class's constructor
};

}  // namespace hongsim
