#pragma once
// The dual-rotor + two-elevon mixer shared by the SEA and CEA plugins: allocation by the
// minimum-norm inverse of the effectiveness (effectiveness.h; = the paper's eq. (3) with its
// equal distribution), then explicit sequential desaturation in the spirit of PX4's
// ControlAllocationSequentialDesaturation with airmode disabled, then the cyclic throttle
// law, eq. (1). The two plugins differ only in their effectiveness (SEA: pitch by the
// swashplateless amplitude, K_a > 0, K_ep = 0; CEA: pitch by the elevons, K_a = 0, K_ep > 0),
// so saturation is handled identically for both by construction.
//
// Desaturation, in ESC throttle units (after battery compensation), U in [0, 1]:
//   motor i runs C_i - A <= U_i <= C_i + A over a revolution, with C_1,2 = c -+ d
//   (collective c, roll half-difference d) and one amplitude A = |a| for both rotors.
//   0. |a| <= A_max (the swashplateless rotor's linear range).                [pitch flag]
//   1. Thrust gives way at the top: if c + |d| + |a| > 1, lower c to
//      max(1 - |d| - |a|, min(c, 0.5)) (never below mid-range, where headroom is largest);
//      never raise c to make room at the bottom (PX4 airmode off: a zero-thrust demand
//      keeps the motors at idle on the ground). A demand below zero clips to c = 0.
//                                                                              [thrust flag]
//   2. Roll is kept within [0, 1]: |d| <= min(c, 1 - c).                       [roll flag]
//   3. Pitch amplitude uses the headroom C leaves (the paper's A <= C, A <= U_max - C):
//      |a| <= min(C_i, 1 - C_i) over both rotors.                             [pitch flag]
//      So on the motors thrust yields to roll and pitch, and roll is kept over pitch.
//   4. Amplitude deadzone: |a| < A_deadzone -> 0 (PULSAR's SWASH_SIN_DEADZONE; no flag: the
//      rate integrator is what overcomes it).
// Elevons, hinge angles h_1 = delta_1, h_2 = -delta_2, |h_j| <= h_max: split into the
//   symmetric (pitch) part p = (h_1 + h_2)/2 and the differential (yaw) part y = (h_1 - h_2)/2.
//   5. Pitch first: |p| <= h_max.                                              [pitch flag]
//   6. Then yaw in what is left: |y| <= h_max - |p|.                           [yaw flag]
//   (SEA: p = 0, so only yaw can saturate the elevons - the point of the paper.)
// Saturation flags carry the sign of the demand that was cut (PX4 convention, for the rate
// integrators' anti-windup); allocated_* is the wrench the final commands deliver through
// the effectiveness.
#include <algorithm>
#include <cmath>

#include "effectiveness.h"
#include "fsw/cyclic_throttle.h"
#include "fsw/plugin_abi.h"

namespace hongsim::mixer {

struct MixerParams {
  EffectivenessParams effectiveness;
  double C0 = 0;              // throttle offset of the linearised thrust model
  double gamma0_rad = 0;      // lag compensation of the cyclic law (SEA)
  double A_max = 0;           // amplitude limit, throttle (SEA)
  double A_deadzone = 0;      // amplitude deadzone, throttle (SEA)
  double elevon_max_rad = 0;  // hinge-angle limit
  // Battery compensation as PULSAR: k = V_nominal / V_bat, clamped to [1/k_max, k_max],
  // scales the amplitude and/or the nominal throttle (1 when V_bat is unknown).
  double V_nominal = 0;
  bool battery_comp_amplitude = false;
  bool battery_comp_nominal = false;
  double battery_comp_max = 1;
};

// Spin sign s_i of rotor i about the thrust axis (+1 CCW): mjcf/hong_he.xml rotor 1 CCW,
// rotor 2 CW. The lag compensation enters eq. (1) as +s_i gamma0.
inline constexpr double kSpinSign[HS_NUM_ROTORS] = {+1.0, -1.0};

class DualRotorElevonMixer {
 public:
  // Returns false (and leaves the mixer unusable) if the effectiveness is rank deficient.
  bool configure(const MixerParams& p) {
    params_ = p;
    B_ = effectiveness_matrix(p.effectiveness);
    return allocation_matrix(B_, M_);
  }
  const MixerParams& params() const { return params_; }
  const Effectiveness& effectiveness() const { return B_; }
  const Allocation& allocation() const { return M_; }

  void reset() {}  // stateless: every tick depends only on its input

  double battery_scale(double v_bat) const {
    if (!(v_bat > 0) || !(params_.V_nominal > 0)) return 1.0;
    const double k_max = std::max(1.0, params_.battery_comp_max);
    return std::clamp(params_.V_nominal / v_bat, 1.0 / k_max, k_max);
  }

  void step(const hsMixerInput& in, hsMixerOutput& out) const {
    out = hsMixerOutput{};
    // A non-finite demand component (a controller bug) is treated as zero, never passed on.
    const Wrench w(finite_or_zero(in.thrust), finite_or_zero(in.torque[0]),
                   finite_or_zero(in.torque[1]), finite_or_zero(in.torque[2]));
    const ActuatorVector u = M_ * w;  // unconstrained, eq. (3)

    const double k = battery_scale(in.battery_voltage);
    const double kC = params_.battery_comp_nominal ? k : 1.0;
    const double kA = params_.battery_comp_amplitude ? k : 1.0;

    // Rotors, in ESC throttle units.
    double c = kC * (params_.C0 + 0.5 * (u[kC1] + u[kC2]));
    double d = kC * 0.5 * (u[kC2] - u[kC1]);   // C_1 = c - d, C_2 = c + d
    double a = kA * 0.5 * (u[kA1] + u[kA2]);   // equal distribution: a_1 = a_2
    const int sx = sign_of(w[kTauX]), sy = sign_of(w[kTauY]), sz = sign_of(w[kTauZ]);

    if (clip(a, params_.A_max)) flag_torque(out, 1, sy);                  // 0
    const double spread = std::fabs(d) + std::fabs(a);                    // 1
    if (c + spread > 1.0) {
      const double c_new = std::max(1.0 - spread, std::min(c, 0.5));
      if (c_new < c - kCutTolerance) out.thrust_saturated = +1;
      c = std::min(c, c_new);
    }
    if (c < 0.0) { c = 0.0; out.thrust_saturated = -1; }
    if (c > 1.0) { c = 1.0; out.thrust_saturated = +1; }
    if (clip(d, std::min(c, 1.0 - c))) flag_torque(out, 0, sx);           // 2
    const double a_head = std::max(0.0, std::min(c - std::fabs(d), 1.0 - c - std::fabs(d)));
    if (clip(a, a_head)) flag_torque(out, 1, sy);                         // 3
    if (std::fabs(a) < params_.A_deadzone) a = 0.0;                       // 4

    const double C[HS_NUM_ROTORS] = {c - d, c + d};
    const double A = std::fabs(a);
    const double phi = a < 0.0 ? M_PI : 0.0;  // thrust excess at +x (+tau_y) or -x
    for (int i = 0; i < HS_NUM_ROTORS; ++i) {
      out.nominal[i] = C[i];
      out.amplitude[i] = A;
      out.phase[i] = phi;
      const CyclicCommand cmd{C[i], A, phi, params_.gamma0_rad};
      const double theta = std::isfinite(in.rotor_angle[i]) ? in.rotor_angle[i] : 0.0;
      out.throttle[i] = A > 0.0 ? cyclic_throttle(cmd, theta, kSpinSign[i]) : std::clamp(C[i], 0.0, 1.0);
    }

    // Elevons, hinge angles.
    const double h_max = params_.elevon_max_rad;
    const double h1 = u[kDelta1], h2 = -u[kDelta2];
    double p = 0.5 * (h1 + h2), y = 0.5 * (h1 - h2);
    if (clip(p, h_max)) flag_torque(out, 1, sy);                          // 5
    if (clip(y, h_max - std::fabs(p))) flag_torque(out, 2, sz);           // 6
    out.servo[0] = p + y;
    out.servo[1] = p - y;
    out.deflection[0] = out.servo[0];
    out.deflection[1] = -out.servo[1];

    // What the commands deliver, in the effectiveness' nominal-voltage units.
    ActuatorVector u_out;
    u_out << C[0] / kC - params_.C0, C[1] / kC - params_.C0, a / kA, a / kA,
        out.deflection[0], out.deflection[1];
    const Wrench w_out = B_ * u_out;
    out.allocated_thrust = w_out[kThrust];
    for (int j = 0; j < 3; ++j) out.allocated_torque[j] = w_out[kTauX + j];
  }

 private:
  // Cuts below this (throttle, rad) are rounding, not saturation: enforced, not flagged.
  static constexpr double kCutTolerance = 1e-12;
  static int sign_of(double v) { return (v > 0) - (v < 0); }
  static double finite_or_zero(double v) { return std::isfinite(v) ? v : 0.0; }
  // |v| <= limit (limit >= 0); true if that cut a real part of the demand.
  static bool clip(double& v, double limit) {
    limit = std::max(0.0, limit);
    if (!(std::fabs(v) > limit)) return false;
    const bool real_cut = std::fabs(v) > limit + kCutTolerance;
    v = std::copysign(limit, v);
    return real_cut;
  }
  // Axis 0..2 = x..z; the cut demand had sign s.
  static void flag_torque(hsMixerOutput& out, int axis, int s) {
    if (s > 0) out.torque_saturated_positive[axis] = 1;
    if (s < 0) out.torque_saturated_negative[axis] = 1;
  }

  MixerParams params_;
  Effectiveness B_ = Effectiveness::Zero();
  Allocation M_ = Allocation::Zero();
};

}  // namespace hongsim::mixer
