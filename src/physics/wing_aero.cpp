#include "physics/wing_aero.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "physics/rotor_aero.h"
#include "physics/elevon_ground_effect.h"
#include "physics/fast_atan2.h"
#include "physics/held_update.h"
#include "physics/rotor_geometry.h"
#include "physics/rotor_slipstreams.h"
#include "physics/servo_effect.h"
#include "sim/model.h"
#include "sim/params.h"

namespace hongsim {
namespace {

constexpr const char* kSurfaceName[] = {"wing", "canard", "elevon"};

double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

std::string prefix(AeroSurface s) { return std::string("wing_aero.") + kSurfaceName[static_cast<int>(s)]; }

// Polar of a finite surface: lifting-line lift slope and induced drag folded into the
// section polar's linear and quadratic terms.
AirfoilPolarParams finite_span_polar(const mjModel* m, AeroSurface s) {
  const std::string p = prefix(s);
  AirfoilPolarParams pp = AirfoilPolarParams::from_model(m, p.c_str());
  pp.viterna = param(m, p + ".post_stall") == 1;
  const double ar = param(m, p + ".aspect_ratio");
  const double e = param(m, p + ".oswald");
  const double a3 = pp.cl_alpha / (1 + pp.cl_alpha / (M_PI * e * ar));
  pp.cl0 *= a3 / pp.cl_alpha;
  pp.cl_alpha = a3;
  pp.cd2 += a3 * a3 / (M_PI * e * ar);
  return pp;
}

// Explicit geometry must agree with the MJCF geom that draws the surface (when present).
void check_geom(const mjModel* m, const char* geom, const std::string& what, double expected, int axis,
                bool full_size, double offset = 0) {
  const int g = optional_id(m, mjOBJ_GEOM, geom);
  if (g < 0) return;
  const double size = m->geom_size[3 * g + axis];
  const double actual = full_size ? 2 * size : m->geom_pos[3 * g + axis] + offset * size;
  if (std::fabs(actual - expected) > 1e-3) {
    std::ostringstream os;
    os << "wing_aero: " << what << " = " << expected << " m but geom '" << geom << "' gives " << actual
       << " m; keep mjcf/airframe_aero.xml and the airframe geoms consistent";
    throw std::runtime_error(os.str());
  }
}

double wrap_angle(double a) { return a > M_PI ? a - 2 * M_PI : (a < -M_PI ? a + 2 * M_PI : a); }

// How a strip's flow angle becomes lift beyond its plain polar.
struct StripLoading {
  double alpha_shift = 0;      // added to the flow angle: the flap carry-over ahead of an elevon
  double flow_factor = 1;      // eta: cl = eta cl(alpha + shift) + (1 - eta) cl(reference)
  double reference_alpha = 0;  // the angle whose lift is kept whole: the shift, or an elevon's
                               // own deflection
};

// Force of one strip for relative air velocity u (world) at flow angle alpha_flow =
// atan2(-u.n, u.c), 1/2 rho S folded into h; x_cp = centre of pressure, fraction of the chord
// from the leading edge.
inline void strip_force(const AirfoilPolarTable& polar, const CentreOfPressureTable& cop, double half_rho_area,
                        const double u[3], const double c[3], const double n[3], double alpha_flow,
                        const StripLoading& load, double f[3], double* x_cp) {
  const double uc = dot3(u, c), un = dot3(u, n);
  const double v2 = uc * uc + un * un;
  if (v2 < 1e-12) {
    f[0] = f[1] = f[2] = 0.0;
    *x_cp = 0.25;
    return;
  }
  const double alpha = wrap_angle(alpha_flow + load.alpha_shift);
  LiftDrag ld = polar(alpha);
  if (load.flow_factor != 1.0)
    ld.cl = load.flow_factor * ld.cl + (1 - load.flow_factor) * polar(load.reference_alpha).cl;
  *x_cp = cop(alpha);
  const double k = half_rho_area * std::sqrt(v2);
  // Lift along (un c - uc n)/|u|, drag along (uc c + un n)/|u|.
  const double fc = k * (ld.cl * un + ld.cd * uc);
  const double fn = k * (-ld.cl * uc + ld.cd * un);
  for (int i = 0; i < 3; ++i) f[i] = fc * c[i] + fn * n[i];
}

}  // namespace

CentreOfPressureTable::CentreOfPressureTable(const AirfoilPolarParams& p)
    : AngleTable([&p](double a) {
        const double sigma = stall_weight(p, a);
        return (1 - sigma) * 0.25 + sigma * flat_plate_centre_of_pressure(a);
      }) {}

WingAero::WingAero(const mjModel* m, StateLayout& layout, const RotorAero* rotors)
    : ground_(m),
      propwash_(PropwashParams::from_model(m)),
      rotors_(rotors),
      airframe_body_(require_id(m, mjOBJ_BODY, "airframe")),
      rho_(param(m, "air.density")),
      flap_carryover_(param(m, "wing_aero.flap_carryover")),
      flap_section_load_(param(m, "wing_aero.flap_section_load") != 0),
      flap_share_(finite_span_polar(m, AeroSurface::kWing), param(m, "wing_aero.wing.chord") /
                                             (param(m, "wing_aero.wing.chord") + param(m, "wing_aero.elevon.chord"))),
      on_(effect_enabled(m, "wing_aero")),
      ground_effect_on_(effect_enabled(m, "elevon_ground_effect")),
      ground_k_(param(m, "elevon_ground_effect.k")),
      ground_h0_(param(m, "elevon_ground_effect.h0")) {
  for (AeroSurface s : {AeroSurface::kWing, AeroSurface::kCanard, AeroSurface::kElevon}) {
    const AirfoilPolarParams pp = finite_span_polar(m, s);
    surfaces_.push_back({AirfoilPolarTable(pp), CentreOfPressureTable(pp), pp.cl_alpha});
  }
  auto add_surface = [&](AeroSurface s, int body, int elevon, double x, double y0, double z_qc) {
    const std::string p = prefix(s);
    const double span = param(m, p + ".span"), chord = param(m, p + ".chord");
    const int n = static_cast<int>(param(m, p + ".strips"));
    const double w = span / n;
    for (int k = 0; k < n; ++k) {
      AeroStrip st{};
      st.surface = s;
      st.body = body;
      st.elevon = elevon;
      st.p_L[0] = x;
      st.p_L[1] = y0 - 0.5 * span + (k + 0.5) * w;
      st.p_L[2] = z_qc;
      st.width_m = w;
      st.chord_m = chord;
      st.flap_elevon = -1;
      strips_.push_back(st);
    }
  };

  // Main wing and canard: on the airframe, centred on the span.
  for (AeroSurface s : {AeroSurface::kWing, AeroSurface::kCanard}) {
    const std::string p = prefix(s);
    const double span = param(m, p + ".span"), chord = param(m, p + ".chord");
    const double x = param(m, p + ".x"), le = param(m, p + ".le_z");
    const char* geom = s == AeroSurface::kWing ? "main_wing" : "canard";
    check_geom(m, geom, p + ".span", span, 1, true);
    check_geom(m, geom, p + ".chord", chord, 2, true);
    check_geom(m, geom, p + ".x", x, 0, false);
    check_geom(m, geom, p + ".le_z", le, 2, false, -1.0);
    add_surface(s, airframe_body_, -1, x, 0.0, le + 0.25 * chord);
  }

  // Elevons: on their own bodies (hinge line at the body origin, chord along body +z).
  const double e_span = param(m, "wing_aero.elevon.span"), e_chord = param(m, "wing_aero.elevon.chord");
  const std::vector<RotorRef> rotor_refs = rotors ? rotors->rotors() : std::vector<RotorRef>{};
  if (rotor_refs.size() > static_cast<std::size_t>(RotorSlipstreams::kMaxRotors))
    throw std::runtime_error("wing_aero: at most " + std::to_string(RotorSlipstreams::kMaxRotors) + " rotors");
  for (const ElevonRef& ref : find_elevons(m)) {
    const std::string name = "elevon" + std::to_string(ref.index);
    const int body = require_id(m, mjOBJ_BODY, name);
    const int hinge = m->dof_jntid[ref.hinge_dof];
    const double* q = m->body_quat + 4 * body;
    if (m->body_parentid[body] != airframe_body_ || std::fabs(q[0]) < 1 - 1e-9 ||
        std::fabs(m->jnt_axis[3 * hinge + 1] - 1) > 1e-9)
      throw std::runtime_error("wing_aero: body '" + name +
                               "' must be a child of 'airframe' with its axes, hinged about +y");
    const std::string g = name + "_geom";
    check_geom(m, g.c_str(), "wing_aero.elevon.span", e_span, 1, true);
    check_geom(m, g.c_str(), "wing_aero.elevon.chord", e_chord, 2, true);
    check_geom(m, g.c_str(), "wing_aero.elevon leading edge (hinge line)", 0.0, 2, false, -1.0);
    // The rotor whose slipstream the elevon sits in: nearest hub along the span.
    int rotor = -1;
    double best = 1e9;
    const double y_e = m->body_pos[3 * body + 1];
    for (std::size_t i = 0; i < rotor_refs.size(); ++i) {
      const double dy = std::fabs(rotor_refs[i].p_PR[1] - y_e);
      if (rotor_refs[i].parent_body == airframe_body_ && dy < best) {
        best = dy;
        rotor = static_cast<int>(i);
      }
    }
    const int j = static_cast<int>(elevons_.size());
    if (j == 0) elevon_strip0_ = static_cast<int>(strips_.size());
    elevons_.push_back({body, ref.hinge_qpos, rotor, e_chord, static_cast<int>(strips_.size()), 0});
    add_surface(AeroSurface::kElevon, body, j, 0.0, 0.0, 0.25 * e_chord);
    elevons_.back().n_strips = static_cast<int>(strips_.size()) - elevons_.back().first_strip;
  }
  if (elevons_.size() > static_cast<std::size_t>(kMaxElevons) ||
      static_cast<int>(strips_.size()) - elevon_strip0_ > kMaxElevonStrips)
    throw std::runtime_error("wing_aero: at most " + std::to_string(kMaxElevons) + " elevons and " +
                             std::to_string(kMaxElevonStrips) + " elevon strips in all");

  // Flap carry-over: wing strips whose span overlaps an elevon's.
  for (AeroStrip& st : strips_) {
    if (st.surface != AeroSurface::kWing) continue;
    const double a0 = st.p_L[1] - 0.5 * st.width_m, a1 = st.p_L[1] + 0.5 * st.width_m;
    for (std::size_t j = 0; j < elevons_.size(); ++j) {
      const double y = m->body_pos[3 * elevons_[j].body + 1];
      const double overlap = std::min(a1, y + 0.5 * e_span) - std::max(a0, y - 0.5 * e_span);
      if (overlap > 0) {
        st.flap_elevon = static_cast<int>(j);
        st.flap_overlap = overlap / st.width_m;
      }
    }
  }
  telemetry_offset_ = layout.reserve("wing_aero.telemetry", WingAeroTelemetry::size(n_elevons()));
  // Evaluation rate: every interval_-th physics step, forces held in between.
  interval_ = steps_per_update(param(m, "wing_aero.update_hz"), m->opt.timestep);
  hold_offset_ = layout.reserve("wing_aero.hold", 1 + 6 * (n_elevons() + 1));
}

void WingAero::reset(const mjModel*, mjData* d) const {
  std::fill(d->userdata + hold_offset_, d->userdata + hold_offset_ + 1 + 6 * (n_elevons() + 1), 0.0);
  double* tel = d->userdata + telemetry_offset_;
  std::fill(tel, tel + WingAeroTelemetry::size(n_elevons()), 0.0);
  for (int j = 0; j < n_elevons(); ++j) {
    tel[WingAeroTelemetry::kElevon + WingAeroTelemetry::kElevonSize * j + WingAeroTelemetry::kGroundFactor] = 1.0;
    tel[WingAeroTelemetry::kElevon + WingAeroTelemetry::kElevonSize * j + WingAeroTelemetry::kHeightOverD] = -1.0;
  }
}

void WingAero::step(const mjModel* m, mjData* d, const StepContext& ctx) const {
  if (!on_) return;
  // Zero-order hold between evaluations: re-apply the forces of the last one.
  double* hold = d->userdata + hold_offset_;
  const int ne_hold = n_elevons();
  if (!update_due(hold[0], interval_)) {
    for (int b = 0; b <= ne_hold; ++b) {
      const int id = b == 0 ? airframe_body_ : elevons_[b - 1].body;
      for (int i = 0; i < 6; ++i) d->xfrc_applied[6 * id + i] += hold[1 + 6 * b + i];
    }
    return;
  }
  const double t = d->time;
  const double* R_WA = d->xmat + 9 * airframe_body_;
  const double* p_WA = d->xpos + 3 * airframe_body_;
  const double wing_normal_W[3] = {R_WA[0], R_WA[3], R_WA[6]};

  // 1. The rotors' slipstreams this step.
  const RotorSlipstreams slip_tubes =
      current_slipstreams(m, d, rotors_, propwash_, *ctx.wind, wing_normal_W, rho_);

  // 2. Elevon deflections and ground factors: one ray per elevon strip, from its trailing
  // edge along the slipstream of its rotor (world down without one).
  const int ne = n_elevons();
  double deflection[kMaxElevons], ground[kMaxElevons], hinge_moment[kMaxElevons], slip[kMaxElevons],
      slip_weight[kMaxElevons];
  double strip_ground[kMaxElevonStrips];
  double* tel = d->userdata + telemetry_offset_;
  const double diameter = rotors_ ? 2 * rotors_->radius() : 1.0;
  for (int j = 0; j < ne; ++j) {
    const Elevon& e = elevons_[j];
    deflection[j] = d->qpos[e.hinge_qpos];
    const double* R = d->xmat + 9 * e.body;
    const double* p = d->xpos + 3 * e.body;
    double dir[3] = {0, 0, -1};
    if (e.rotor >= 0 && e.rotor < slip_tubes.count)
      for (int i = 0; i < 3; ++i) dir[i] = -slip_tubes.tubes[e.rotor].axis_W[i];
    // The hinge lies one chord up the elevon's -z from the trailing edge: its distance along
    // the ray is the trailing edge's + chord (z_e . dir), exact for a surface normal to the
    // slipstream; the same for every strip of the elevon.
    const double hinge_above_te_d =
        e.chord_m * std::max(0.0, R[2] * dir[0] + R[5] * dir[1] + R[8] * dir[2]) / diameter;
    double k_sum = 0, hd_sum = 0;
    int hits = 0;
    for (int k = 0; k < e.n_strips; ++k) {
      const AeroStrip& st = strips_[e.first_strip + k];
      const double te_L[3] = {st.p_L[0], st.p_L[1], e.chord_m};
      double te[3];
      mju_rotVecMat(te, te_L, R);
      mju_addTo3(te, p);
      const double h = ground_.distance(m, d, te, dir);
      const double h_over_d = h < 0 ? -1.0 : h / diameter;
      const double hinge_over_d = h_over_d + hinge_above_te_d;
      const double g =
          ground_effect_on_ ? elevon_ground_factor(h_over_d, hinge_over_d, ground_k_, ground_h0_) : 1.0;
      strip_ground[e.first_strip - elevon_strip0_ + k] = g;
      k_sum += g;
      if (h >= 0) {
        hd_sum += h_over_d;
        ++hits;
      }
    }
    ground[j] = k_sum / e.n_strips;
    hinge_moment[j] = slip[j] = slip_weight[j] = 0.0;
    double* te_tel = tel + WingAeroTelemetry::kElevon + WingAeroTelemetry::kElevonSize * j;
    te_tel[WingAeroTelemetry::kGroundFactor] = ground[j];
    te_tel[WingAeroTelemetry::kHeightOverD] = hits ? hd_sum / hits : -1.0;
  }

  // 3. Strips.
  double acc_F[kMaxElevons + 1][3] = {}, acc_M[kMaxElevons + 1][3] = {};
  int body = -1;
  const double *R = nullptr, *pb = nullptr, *w_W = nullptr, *v_com = nullptr, *com = nullptr;
  for (const AeroStrip& st : strips_) {
    if (st.body != body) {  // strips are grouped by body
      body = st.body;
      R = d->xmat + 9 * body;
      pb = d->xpos + 3 * body;
      w_W = d->cvel + 6 * body;  // [angular; linear at the root's subtree centre of mass]
      v_com = w_W + 3;
      com = d->subtree_com + 3 * m->body_rootid[body];
    }
    // Strip axes are the body's: chord +z, normal +x, span +y (columns of R).
    const double c_W[3] = {R[2], R[5], R[8]}, n_W[3] = {R[0], R[3], R[6]}, e_W[3] = {R[1], R[4], R[7]};
    const double* q = st.p_L;
    const double p_W[3] = {pb[0] + R[0] * q[0] + R[1] * q[1] + R[2] * q[2],
                           pb[1] + R[3] * q[0] + R[4] * q[1] + R[5] * q[2],
                           pb[2] + R[6] * q[0] + R[7] * q[1] + R[8] * q[2]};
    const double r_c[3] = {p_W[0] - com[0], p_W[1] - com[1], p_W[2] - com[2]};
    double wind_W[3];
    ctx.wind->velocity_W(p_W, t, wind_W);
    // Air relative to the strip point: wind - (v_com + w x r).
    const double u_W[3] = {wind_W[0] - v_com[0] - (w_W[1] * r_c[2] - w_W[2] * r_c[1]),
                           wind_W[1] - v_com[1] - (w_W[2] * r_c[0] - w_W[0] * r_c[2]),
                           wind_W[2] - v_com[2] - (w_W[0] * r_c[1] - w_W[1] * r_c[0])};

    const SlipstreamSample slip_here = slip_tubes.sample(propwash_, p_W, e_W, st.width_m, st.elevon < 0);
    const double frac = slip_here.fraction;
    double dv_W[3] = {slip_here.dv_W[0], slip_here.dv_W[1], slip_here.dv_W[2]};
    double shift_in = 0.0, shift_out = 0.0;
    if (st.elevon >= 0) {
      const double g = std::sqrt(strip_ground[&st - strips_.data() - elevon_strip0_]);  // q_slip ∝ k
      for (int k = 0; k < 3; ++k) dv_W[k] *= g;
      slip[st.elevon] += frac * mju_norm3(dv_W);
      slip_weight[st.elevon] += 1.0;
    }
    if (st.flap_elevon >= 0) {
      shift_out = flap_carryover_ * st.flap_overlap * deflection[st.flap_elevon];
      shift_in = shift_out * ground[st.flap_elevon];
    }

    const Surface& surf = surfaces_[static_cast<int>(st.surface)];
    // Immersed and free parts, each at its own centre of pressure along the chord.
    double f_W[3] = {0, 0, 0}, m_W[3] = {0, 0, 0};
    for (int part = 0; part < 2; ++part) {
      const double share = part == 0 ? frac : 1 - frac;
      if (share <= 0) continue;
      double u_part[3] = {u_W[0], u_W[1], u_W[2]};
      if (part == 0) mju_addTo3(u_part, dv_W);
      const double alpha_flow = fast_atan2(-dot3(u_part, n_W), dot3(u_part, c_W));
      StripLoading load;
      load.alpha_shift = load.reference_alpha = part == 0 ? shift_in : shift_out;
      // Jet-boundary relief of the flow angle's lift inside the slipstream (wing and canard;
      // the elevons' with the section's below).
      const double jet = part == 0 ? propwash_.jet_lift_factor : 1.0;
      if (st.elevon < 0) load.flow_factor = jet;
      double chord = st.chord_m;
      if (flap_section_load_ && st.elevon >= 0) {
        // The elevon carries only the flap's share of the section's angle-of-attack load; its
        // own deflection's load stays whole.
        const double delta = deflection[st.elevon];
        load.flow_factor = jet * flap_share_(wrap_angle(alpha_flow - delta));
        load.reference_alpha = delta;
      } else if (flap_section_load_ && st.flap_elevon >= 0) {
        // ... and the wing ahead the rest: its strip spans that part of the flap's chord. The
        // carry-over shift is rescaled so the flap's lift stays the same.
        const double k = flap_share_(alpha_flow);
        chord += st.flap_overlap * (1 - k) * elevons_[st.flap_elevon].chord_m;
        load.alpha_shift *= st.chord_m / chord;
        load.reference_alpha = load.alpha_shift;
      }
      double f[3], x_cp;
      strip_force(surf.polar, surf.cop, 0.5 * rho_ * st.width_m * chord * share, u_part, c_W, n_W, alpha_flow, load,
                  f, &x_cp);
      // Centre of pressure from the leading edge (p_L is the strip's own quarter chord).
      const double off = x_cp * chord - 0.25 * st.chord_m;
      const double pc[3] = {p_W[0] + off * c_W[0], p_W[1] + off * c_W[1], p_W[2] + off * c_W[2]};
      mju_addTo3(f_W, f);
      m_W[0] += pc[1] * f[2] - pc[2] * f[1];
      m_W[1] += pc[2] * f[0] - pc[0] * f[2];
      m_W[2] += pc[0] * f[1] - pc[1] * f[0];
    }

    // Sum per body: force and moment about the world origin (one cross product per strip).
    double* acc = acc_F[st.elevon + 1];
    double* accm = acc_M[st.elevon + 1];
    acc[0] += f_W[0];
    acc[1] += f_W[1];
    acc[2] += f_W[2];
    accm[0] += m_W[0];
    accm[1] += m_W[1];
    accm[2] += m_W[2];
  }

  // 4. Apply: xfrc_applied acts at each body's centre of mass, M_com = M_origin - x_com x F.
  double force_W[3] = {0, 0, 0}, moment_W[3] = {0, 0, 0};
  for (int b = 0; b <= ne; ++b) {
    const int id = b == 0 ? airframe_body_ : elevons_[b - 1].body;
    double arm[3];
    mju_cross(arm, d->xipos + 3 * id, acc_F[b]);
    double* xfrc = d->xfrc_applied + 6 * id;
    double* held = hold + 1 + 6 * b;
    for (int i = 0; i < 3; ++i) {
      held[i] = acc_F[b][i];
      held[3 + i] = acc_M[b][i] - arm[i];
      xfrc[i] += held[i];
      xfrc[3 + i] += held[3 + i];
      force_W[i] += acc_F[b][i];
      moment_W[i] += acc_M[b][i];
    }
    if (b > 0) {  // aerodynamic moment about the hinge line (body origin, axis +y)
      const double* Re = d->xmat + 9 * id;
      mju_cross(arm, d->xpos + 3 * id, acc_F[b]);
      const double axis_W[3] = {Re[1], Re[4], Re[7]};
      double m_hinge[3];
      mju_sub3(m_hinge, acc_M[b], arm);
      hinge_moment[b - 1] = dot3(m_hinge, axis_W);
    }
  }
  // Totals about the airframe origin.
  double arm[3];
  mju_cross(arm, p_WA, force_W);
  mju_subFrom3(moment_W, arm);

  mju_mulMatTVec(tel + WingAeroTelemetry::kForce, R_WA, force_W, 3, 3);
  mju_mulMatTVec(tel + WingAeroTelemetry::kMoment, R_WA, moment_W, 3, 3);
  for (int j = 0; j < ne; ++j) {
    double* te_tel = tel + WingAeroTelemetry::kElevon + WingAeroTelemetry::kElevonSize * j;
    te_tel[WingAeroTelemetry::kHingeMoment] = hinge_moment[j];
    te_tel[WingAeroTelemetry::kSlipSpeed] = slip_weight[j] > 0 ? slip[j] / slip_weight[j] : 0.0;
  }
}

}  // namespace hongsim
