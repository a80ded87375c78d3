#pragma once
// Controller parameters under their PX4 names (DESIGN §3: scenarios set them by name).
//
// Units. Names, structure and the meaning of each parameter follow PX4 (v1.12-1.14
// multicopter position, attitude and rate control). Where PX4 uses degrees (tilt and
// rate limits) the value is in degrees here too, so that a PX4 parameter file reads the
// same; the controllers convert. One deliberate difference: PX4's rate controller outputs a
// *normalised* torque (-1..1), whose scale depends on the airframe's actuator effectiveness.
// Here the rate controller outputs a physical angular-acceleration demand (rad/s^2) that is
// turned into a torque with the body inertia, so the MC_*RATE_* gains are physical:
// P in 1/s (rad/s^2 per rad/s), I in 1/s^2, D dimensionless (rad/s^2 per rad/s^2 of measured
// angular acceleration), FF in 1/s, INT_LIM in rad/s^2. They are therefore independent of
// the actuation (SEA or CEA); the mixer owns the actuator effectiveness.
//
// Thrust normalisation: "normalised thrust" is thrust / maximum collective thrust (0..1),
// linear in Newtons (PX4's THR_MDL_FAC = 1). MPC_THR_HOVER is then 1 / (thrust-to-weight).
// The position controller converts with f [N] = m g |T_norm| / MPC_THR_HOVER.
//
// Names prefixed HS_ are hongsim's own (no PX4 equivalent), documented where declared.
// Default values: the member initialisers below are the defaults for Hong He (2.25 kg,
// I_B = diag(0.1255, 0.0505, 0.0790) kg m^2, thrust/weight 2.5); default_params() returns
// them. The stock PX4 default is given in brackets where it differs.
#include <string>
#include <vector>

namespace hongsim::control {

struct PositionControlParams {
  // Position loop (P): velocity setpoint = P * position error.
  double MPC_XY_P = 1.0;            // [1/s] horizontal position gain [PX4 0.95]
  double MPC_Z_P = 1.0;             // [1/s] vertical position gain
  // Velocity loop (PID -> acceleration setpoint). D acts on the measured acceleration.
  double MPC_XY_VEL_P_ACC = 3.0;    // [1/s]   (m/s^2 per m/s) [PX4 1.8: 11 % overshoot on a
                                    //          raw 1 m step with D 0.2; 3.0 gives 2 %]
  double MPC_XY_VEL_I_ACC = 0.6;    // [1/s^2] (m/s^2 per m) [PX4 0.4]
  double MPC_XY_VEL_D_ACC = 0.2;    // [-]     (m/s^2 per m/s^2)
  double MPC_Z_VEL_P_ACC = 4.0;     // [1/s]
  double MPC_Z_VEL_I_ACC = 2.0;     // [1/s^2]
  double MPC_Z_VEL_D_ACC = 0.0;     // [-]
  // HS_VEL_D_FF = 0 (PX4): the D term acts on the measured acceleration, -D a, and so
  // opposes an acceleration feed-forward: a steady tracking error of D |a_ff| / (P_vel P_pos)
  // on curved trajectories (10 cm at 1.6 m/s^2 with these gains). 1: D acts on the
  // acceleration error, D (a_ff - a), where a feed-forward is given (same as 0 without).
  int HS_VEL_D_FF = 0;
  // Limits.
  double MPC_XY_VEL_MAX = 5.0;      // [m/s] horizontal velocity setpoint limit [PX4 12: a
                                    //        tail-sitter in hover drags its wing sideways]
  double MPC_Z_VEL_MAX_UP = 3.0;    // [m/s] climb-rate limit
  double MPC_Z_VEL_MAX_DN = 1.5;    // [m/s] descent-rate limit
  double MPC_TILTMAX_AIR = 45.0;    // [deg] maximum tilt of the thrust direction from vertical
  double MPC_THR_HOVER = 0.4;       // [-] normalised hover thrust = 1/(thrust/weight) [PX4 0.5]
  double MPC_THR_MIN = 0.12;        // [-] minimum normalised collective thrust
  double MPC_THR_MAX = 1.0;         // [-] maximum normalised collective thrust
  double MPC_THR_XY_MARG = 0.3;     // [-] horizontal thrust kept when vertical thrust has priority
  double MPC_ACC_HOR_MAX = 5.0;     // [m/s^2] horizontal acceleration-demand limit; <= 0 disables.
                                    // (PX4 uses it in the trajectory generator; there is none
                                    // here, so it bounds the controller's horizontal demand.)
  // Heading. 0: yaw setpoint as given by the trajectory (NaN = current yaw, as PX4);
  // 3: "along trajectory", yaw = atan2(v_E, v_N) of a velocity. Others rejected.
  int MPC_YAW_MODE = 0;
  double HS_YAW_VEL_MIN = 0.2;      // [m/s] MPC_YAW_MODE 3: below this horizontal speed the
                                    //        last yaw setpoint is held
  // MPC_YAW_MODE 3, whose velocity: 0 the trajectory's (PX4 "along trajectory", a smooth
  // setpoint), 1 the estimated velocity of the vehicle (ArduPilot's look-ahead yaw; the
  // setpoint then moves with the vehicle's own tracking errors).
  int HS_YAW_VEL_SRC = 0;
};

struct AttitudeControlParams {
  double MC_ROLL_P = 6.5;           // [1/s] roll attitude gain (rad/s per rad)
  double MC_PITCH_P = 6.5;          // [1/s] pitch attitude gain
  double MC_YAW_P = 2.8;            // [1/s] yaw attitude gain
  double MC_YAW_WEIGHT = 0.4;       // [-] 0..1, yaw weight against roll/pitch (tilt first)
  double MC_ROLLRATE_MAX = 220.0;   // [deg/s] roll-rate setpoint limit
  double MC_PITCHRATE_MAX = 220.0;  // [deg/s] pitch-rate setpoint limit
  double MC_YAWRATE_MAX = 200.0;    // [deg/s] yaw-rate setpoint limit
};

struct RateAxisParams {
  double P, I, D, FF, K, INT_LIM;
};

struct RateControlParams {
  // alpha_d = K (P e + I int(e) - D d(w)/dt) + FF w_sp per axis, e = w_sp - w (see units above).
  double MC_ROLLRATE_P = 20.0;      // [1/s]
  double MC_ROLLRATE_I = 20.0;      // [1/s^2]
  double MC_ROLLRATE_D = 0.2;       // [-]
  double MC_ROLLRATE_FF = 0.0;      // [1/s]
  double MC_ROLLRATE_K = 1.0;       // [-] scales P, I and D (PX4's "K" parallel form)
  double MC_RR_INT_LIM = 5.0;       // [rad/s^2] |integrator| limit (0.63 N m on roll)
  double MC_PITCHRATE_P = 20.0;
  double MC_PITCHRATE_I = 20.0;
  double MC_PITCHRATE_D = 0.2;
  double MC_PITCHRATE_FF = 0.0;
  double MC_PITCHRATE_K = 1.0;
  double MC_PR_INT_LIM = 10.0;      // [rad/s^2] (0.51 N m on pitch)
  double MC_YAWRATE_P = 12.0;
  double MC_YAWRATE_I = 8.0;
  double MC_YAWRATE_D = 0.0;
  double MC_YAWRATE_FF = 0.0;
  double MC_YAWRATE_K = 1.0;
  double MC_YR_INT_LIM = 5.0;       // [rad/s^2] (0.40 N m on yaw)
  // Low-pass filter on the measured angular acceleration used by the D term.
  double MC_DTERM_CUTOFF = 30.0;    // [Hz] cutoff; 0 disables the filter
  int HS_DTERM_ORDER = 2;           // 2: Butterworth biquad (PX4 LowPassFilter2p); 1: first order

  RateAxisParams axis(int i) const;  // 0 roll, 1 pitch, 2 yaw
};

struct ControlParams {
  PositionControlParams position;
  AttitudeControlParams attitude;
  RateControlParams rate;
};

// The defaults documented above, for Hong He.
ControlParams default_params();

// Sets a parameter by its PX4 (or HS_) name. Throws std::invalid_argument for an unknown
// name (listing the closest known names), a non-finite value, a value outside the
// parameter's range, or a non-integer value for an integer parameter.
void set_param(ControlParams& params, const std::string& name, double value);
double get_param(const ControlParams& params, const std::string& name);

struct ParamInfo {
  const char* name;
  const char* unit;
  double min, max;  // accepted closed range
  bool integer;
};
// Every known parameter, in declaration order.
const std::vector<ParamInfo>& control_param_info();
std::vector<std::string> control_param_names();
// Up to max_count known names closest to `name` (edit distance, case-insensitive).
std::vector<std::string> closest_param_names(const std::string& name, std::size_t max_count = 5);

}  // namespace hongsim::control
