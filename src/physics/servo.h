#pragma once
// KST DS215MG V3.0 elevon servo (paper, Table I) driven by 50 Hz PWM.
//
// What the flight controller cannot avoid: a command is only seen at the next PWM frame
// (up to 20 ms of sample-and-hold), the gear train slews at a bounded rate, and the
// servo ignores errors inside its deadband. ServoState.position_rad is the servo's
// internal target that the MuJoCo position actuator (gear stiffness/damping) tracks;
// the elevon's inertia and aerodynamic hinge load act through that actuator, not here.
//
// Parameter sources (estimates where noted):
//  - speed 0.08 s/60° at 6 V (KST DS215MG V3.0 spec) => 60°/0.08 s = 13.09 rad/s.
//  - deadband 1 µs (KST spec) ≈ 0.1° at the ~10 µs/° pulse scale => 1.745e-3 rad.
//  - deflection limits ±30° (elevon mechanics, estimate from the paper's photos).
// All dynamic state is in ServoState so the MuJoCo glue can keep it in mjData->userdata.
namespace hongsim {

struct ServoParams {
  double update_hz = 50.0;            // PWM frame rate
  double rate_limit_rad_s = 13.09;    // 60° / 0.08 s at 6 V
  double deadband_rad = 1.745e-3;     // 0.1°
  double min_rad = -0.5235987756;     // -30°
  double max_rad = 0.5235987756;      // +30°

  // Throws std::invalid_argument naming the first out-of-range parameter.
  void validate() const;
};

struct ServoState {
  double latched_cmd_rad = 0.0;    // command captured at the last PWM frame (clamped)
  double position_rad = 0.0;       // rate-limited internal target
  double next_frame_time_s = 0.0;  // time of the next PWM frame (first frame at t = 0)
};

// Servo at rest at position_rad (clamped), with the first frame at t = 0.
ServoState servo_initial_state(const ServoParams& p, double position_rad);

// One physics step [t_s, t_s + dt]: if a PWM frame falls at or before t_s, cmd_rad is
// latched (clamped to [min, max]) and the next frame is scheduled on the fixed 1/update_hz
// grid; then the target moves towards the latched command by at most rate_limit·dt. It
// does not move while |latched − position| <= deadband and it stops at the deadband edge,
// so a settled servo sits deadband short of a command it approached (≤ 0.1°). No allocation.
void servo_step(const ServoParams& p, ServoState& s, double cmd_rad, double t_s, double dt);

}  // namespace hongsim
