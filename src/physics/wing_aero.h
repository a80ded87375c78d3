#pragma once
// Effect "wing_aero": strip theory for the main wing, the canard and the elevons, with the
// rotor slipstreams ("propwash", physics/propwash.h) and the elevons' loss near the ground
// ("elevon_ground_effect", physics/elevon_ground_effect.h). Parameters: mjcf/airframe_aero.xml.
//
// Each surface is cut into equal spanwise strips. A strip's air velocity at its quarter-
// chord point is  u = wind(p) - v_point + slipstream,  v_point from the motion of the body
// the strip belongs to. Its angle of attack is alpha = atan2(-u.n, u.c) in the strip's own
// chord (c, leading -> trailing edge, body +z) / normal (n, body +x) plane; spanwise flow is
// ignored (cross-flow principle). Force = 1/2 rho |u_cn|^2 S (cl L + cd D) with the surface's
// full-circle polar (physics/airfoil_polar.h: linear lift + quadratic drag before stall,
// flat plate after), D along u_cn, L perpendicular: positive alpha (air arriving from the +x
// side) lifts towards -x. The force acts on the chord line at the centre of pressure: the
// quarter chord in attached flow, moving to mid-chord at 90 deg (CentreOfPressureTable).
// The polar's section lift slope a0 is corrected for finite span by
// lifting-line theory, a = a0 / (1 + a0 / (pi e AR)), and the induced drag cl^2/(pi e AR)
// is added as a quadratic term (exact for symmetric sections).
//
// Strips partly inside a slipstream take  f F(u_free + dv) + (1 - f) F(u_free)  with the
// immersed fraction f (exact for a piecewise uniform slipstream, and at most two polar look-
// ups per strip).
//
// Elevons: their strips belong to the elevon bodies, so the hinge angle enters through
// geometry (the strip's chord turns with the body) and the strip forces load the hinge: the
// servo feels the hinge moment. An isolated plate of the elevon's chord misses most of a
// flap's effect: a deflected plain flap changes the circulation of the whole section (thin
// airfoil theory, Glauert: dCl/ddelta = a tau over the full chord). That part is carried by
// the wing strips ahead of each elevon as an angle-of-attack shift  flap_carryover * delta
// (times the strip's span overlap with the elevon and, inside the slipstream, the elevon
// ground factor). With the elevon's own strips this gives the whole 0.28 m section's flap
// lift; its centre of pressure in hover comes out at ~0.58 c (thin-airfoil theory in uniform
// flow: 0.43 c; the slipstream accelerating along the chord loads the elevon more).
//
// All forces are applied through xfrc_applied of the strips' bodies (at their centres of
// mass, with the moment of the offset). The strips are evaluated at `update_hz` (every
// round(1/(update_hz dt)) physics steps) and their forces held in between (zero-order hold,
// state in userdata): the airframe's aerodynamic time scales (chord / speed >= 20 ms, servo
// slews 20-40 ms) are far longer, and the rotors' blade elements, which need every step,
// are a separate effect. Allocation-free.
#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "physics/airfoil_polar.h"
#include "physics/flap_load_share.h"
#include "physics/ground_probe.h"
#include "physics/propwash.h"
#include "sim/effect.h"
#include "sim/state_layout.h"

namespace hongsim {

class RotorAero;

// Quantities the effect publishes in d->userdata every step (offsets from
// WingAero::telemetry()).
struct WingAeroTelemetry {
  static constexpr int kForce = 0;    // 3: total strip force, airframe body frame, N
  static constexpr int kMoment = 3;   // 3: total strip moment about the airframe body origin
                                      //    (the aircraft's centre of mass), body frame, N m
  static constexpr int kElevon = 6;   // per elevon j, kElevonSize values from kElevon + 4 j:
  static constexpr int kGroundFactor = 0;  // k(h) applied (1 if the effect is off)
  static constexpr int kHeightOverD = 1;   // trailing-edge height / prop diameter (-1: no ground)
  static constexpr int kHingeMoment = 2;   // aerodynamic moment about the hinge axis (+y), N m
  static constexpr int kSlipSpeed = 3;     // mean slipstream speed at its strips, m/s
  static constexpr int kElevonSize = 4;
  static int size(int n_elevons) { return kElevon + kElevonSize * n_elevons; }
};

enum class AeroSurface { kWing = 0, kCanard = 1, kElevon = 2 };

// Centre of pressure over the full angle-of-attack circle, fraction of the chord from the
// leading edge: the quarter chord in attached flow, moving aft to mid-chord at 90 deg as the
// section becomes a flat plate (blended with the polar's stall weight).
class CentreOfPressureTable : public AngleTable {
 public:
  explicit CentreOfPressureTable(const AirfoilPolarParams& p);
};

struct AeroStrip {
  AeroSurface surface;
  int body;             // MuJoCo body carrying the strip
  int elevon;           // elevon index (0-based) for elevon strips, else -1
  double p_L[3];        // quarter-chord point at mid span, body frame; the strip's axes
                        // are the body's: chord (leading -> trailing edge) +z, normal +x,
                        // span +y
  double width_m, chord_m;
  int flap_elevon;      // wing strips ahead of an elevon: its index, else -1
  double flap_overlap;  // fraction of the strip's span covered by that elevon
};

class WingAero final : public Effect {
 public:
  // `rotors` may be null (no rotors or no blade-element effect): no slipstream then.
  WingAero(const mjModel* m, StateLayout& layout, const RotorAero* rotors);

  std::string_view name() const override { return "wing_aero"; }
  void reset(const mjModel* m, mjData* d) const override;
  void step(const mjModel* m, mjData* d, const StepContext& ctx) const override;

  const std::vector<AeroStrip>& strips() const { return strips_; }
  const double* telemetry(const mjData* d) const { return d->userdata + telemetry_offset_; }
  int n_elevons() const { return static_cast<int>(elevons_.size()); }
  const PropwashParams& propwash() const { return propwash_; }
  // 3-D lift slope used for a surface, 1/rad.
  double lift_slope(AeroSurface s) const { return surfaces_[static_cast<int>(s)].lift_slope; }
  double flap_carryover() const { return flap_carryover_; }
  bool flap_section_load() const { return flap_section_load_; }
  // The elevon's share of the section's angle-of-attack load (physics/flap_load_share.h).
  double flap_load_share(double alpha_rad) const { return flap_share_(alpha_rad); }
  int update_interval_steps() const { return interval_; }

 private:
  struct Surface {
    AirfoilPolarTable polar;
    CentreOfPressureTable cop;
    double lift_slope;
  };
  struct Elevon {
    int body, hinge_qpos, rotor;  // rotor whose slipstream it sits in (-1: none)
    double chord_m;
    int first_strip, n_strips;    // its strips in strips_ (contiguous, after all others)
  };
  static constexpr int kMaxElevons = 8;
  static constexpr int kMaxElevonStrips = 64;

  std::vector<AeroStrip> strips_;
  std::vector<Surface> surfaces_;
  std::vector<Elevon> elevons_;
  GroundProbe ground_;
  PropwashParams propwash_;
  const RotorAero* rotors_;
  int airframe_body_;
  int elevon_strip0_ = 0;  // index of the first elevon strip
  double rho_;
  double flap_carryover_;
  bool flap_section_load_;
  FlapLoadShareTable flap_share_;
  bool on_, ground_effect_on_;
  double ground_k_, ground_h0_;  // loss at the wall; impingement zone, prop diameters
  int interval_ = 1;  // physics steps per evaluation
  int telemetry_offset_, hold_offset_;
};

}  // namespace hongsim
