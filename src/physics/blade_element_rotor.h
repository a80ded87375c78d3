#pragma once
// Blade-element aerodynamics of the swashplateless rotors (effect "blade_element"), with the
// induced inflow ("induced_inflow") and rotor ground effect ("rotor_ground_effect") it needs.
//
// Each blade is a MuJoCo body on its passive skewed hinge. Every step, each spanwise element
// takes its true velocity from the blade body's motion (vehicle motion, rotation, lead-lag,
// hinge-induced pitch), the wind and the induced inflow; its angle of attack is the built-in
// pitch (helical twist + collective offset) minus the inflow angle, measured in the blade's
// own (hinge-rotated) frame; lift and drag from the polar are applied at the element points.
// So the cyclic moment of a torque-modulated rotor emerges from the hinge dynamics.
//
// Named effect "rotor_thrust_loss" (damaged, chipped blades): the section lift of every
// element of rotor i is scaled by (1 - fraction[i]); profile drag is kept. At fraction 0
// the factor is exactly 1. Parameter in mjcf/rotor.xml; absent from a model = 0.
#include <mujoco/mujoco.h>

#include <vector>

#include "physics/airfoil_polar.h"
#include "physics/induced_inflow.h"
#include "physics/rotor_aero.h"
#include "sim/state_layout.h"

namespace hongsim {

class BladeElementRotor final : public RotorAero {
 public:
  BladeElementRotor(const mjModel* m, StateLayout& layout);

  std::string_view name() const override { return "blade_element"; }
  void reset(const mjModel* m, mjData* d) const override;
  void step(const mjModel* m, mjData* d, const StepContext& ctx) const override;

  InflowState inflow_state(const mjData* d, int rotor) const;

 private:
  struct Element {
    double s_m;          // distance from the hinge along the blade span
    double r_m;          // distance from the shaft axis
    double chord_dr;     // chord * element width, m^2
    double pitch_rad;    // built-in pitch: helical twist + collective offset
  };
  static constexpr int kTipLossSamples = 81;
  static constexpr double kTipLossMaxLambda = 0.4;

  double tip_loss(int element, double lambda) const;

  std::vector<Element> elements_;
  std::vector<double> tip_loss_table_;  // [element][lambda sample]
  AirfoilPolarTable polar_;
  std::vector<double> lift_factor_;  // per rotor: 1 - rotor_thrust_loss.fraction
  double rho_;
  bool aero_on_, inflow_on_, ground_on_;
  InflowModel inflow_model_;
  double min_height_ratio_;
  int inflow_offset_;
};

}  // namespace hongsim
