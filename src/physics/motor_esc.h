#pragma once
// Brushless DC motor + ESC, averaged over the PWM period (T-Motor MN5006 KV450 + F35A).
//
// The ESC is modelled as an ideal averaging converter: the winding sees throttle·V_bus,
// the battery sees throttle·i. The F35A runs BLHeli_32 with synchronous rectification
// (complementary PWM), so the motor current may reverse: when the back-EMF exceeds
// throttle·V_bus the motor brakes actively and returns energy to the pack. That is what
// makes fast once-per-revolution speed modulation (swashplateless cyclic) possible, and
// it is why i and the battery current are signed here.
//
// All dynamic state is in MotorState (one double) so the MuJoCo glue can keep it in
// mjData->userdata. Parameters mirror the MJCF <custom> names motor_esc.* (mjcf/rotor.xml).
namespace hongsim {

// Parameters; the defaults mirror mjcf/rotor.xml, which the model loader overrides by name.
struct MotorEscParams {
  double kv_rpm_per_v = 450.0;       // speed constant (rpm per volt of back-EMF)
  double resistance_ohm = 0.12;      // winding + ESC FETs + leads, phase-to-phase equivalent
  double inductance_h = 4e-5;        // winding inductance; 0 = quasi-static electrics
  double no_load_current_a = 0.5;    // friction + iron loss expressed as an equivalent current
  double current_limit_a = 45.0;     // ESC current limit, applied to |i|
  double latency_s = 5e-5;           // command latency (DShot600 frame + ESC); applied by the caller

  // Throws std::invalid_argument naming the first out-of-range parameter.
  void validate() const;

  // Back-EMF constant K_e [V s/rad] = 60/(2π·kv); in SI units the torque constant K_t
  // [N m/A] equals K_e (energy conservation), ≈ 0.0212 for the MN5006 KV450.
  double back_emf_v_s_per_rad() const;
  double torque_n_m_per_a() const { return back_emf_v_s_per_rad(); }
};

// Dynamic state: the (averaged, DC-equivalent) motor current. Positive = motoring.
struct MotorState {
  double current_a = 0.0;
};

struct MotorEscOutput {
  double shaft_torque_n_m;   // on the rotor, positive in the drive direction
  double battery_current_a;  // drawn from the bus; negative = regeneration into the pack
  double motor_current_a;    // = state current after the step (for logging)
};

// Smoothing speed of the Coulomb-like no-load torque I0·K_t·tanh(ω/ω_ε): avoids a
// discontinuity at ω = 0 while being exact (tanh = 1 in double) above ~20 rad/s.
inline constexpr double kMotorFrictionSmoothing_rad_s = 1.0;

// Advances the motor current over dt and returns torque and bus current.
//   throttle      duty 0..1 as the ESC applies it (the caller delays it by latency_s);
//                 clamped to [0,1]. 0 = all low-side FETs on (short-circuit braking);
//                 BLHeli's coasting "motor stop" state is not modelled.
//   v_bus_v       battery terminal voltage.
//   omega_rad_s   shaft speed relative to the stator, signed in the drive direction.
// L di/dt = throttle·V − K_e·ω − R·i is solved exactly for inputs held constant over dt
// (exponential solution: unconditionally stable, no dependence on dt at steady state);
// then |i| is clamped to the ESC current limit. Torque = K_t·(i − I0·tanh(ω/ω_ε)).
// No allocation; pure apart from the state argument.
MotorEscOutput motor_esc_step(const MotorEscParams& p, MotorState& s, double throttle,
                              double v_bus_v, double omega_rad_s, double dt);

// Analytic steady shaft speed [rad/s] with a quadratic load torque k_Q·ω² (the rotor's
// k_Q, N m/(rad/s)²; 0 allowed), at constant throttle and bus voltage, ω ≥ 0.
// Solves K_t·(i − I0) = k_Q·ω² with i = (throttle·V − K_e·ω)/R exactly (stable root form),
// and on the current-limited branch i = I_lim when the unlimited solution exceeds it.
// Uses tanh(ω/ω_ε) = 1 (valid for ω ≫ ω_ε). Returns 0 if the drive cannot overcome I0.
double motor_steady_speed(const MotorEscParams& p, double throttle, double v_bus_v,
                          double load_k_q);

// Steady motor current [A] at the speed returned by motor_steady_speed.
double motor_steady_current(const MotorEscParams& p, double throttle, double v_bus_v,
                            double load_k_q);

}  // namespace hongsim
