// Airframe aerodynamics: strip theory (wing_aero), the rotor slipstream (propwash), the
// elevons' loss near the ground (elevon_ground_effect), the ground pitch disturbance, and the
// lab fans (sim/fan_wind) acting per strip.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "physics/airfoil_polar.h"
#include "physics/blade_element_rotor.h"
#include "physics/elevon_ground_effect.h"
#include "physics/fast_atan2.h"
#include "physics/flap_load_share.h"
#include "physics/propwash.h"
#include "physics/rotor_slipstreams.h"
#include "physics/wing_aero.h"
#include "sim/composite_wind.h"
#include "sim/fan_wind.h"
#include "sim/hold_weld.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/simulation.h"
#include "support/alloc_counter.h"

namespace hongsim {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kHoverThrust = 11.0;  // N per rotor: 2.25 kg * g / 2 (paper)
// Standing pose: 180 deg about x (body z = world -z, tail down); hover pose likewise.
constexpr double kTailDown[4] = {0, 1, 0, 0};

ModelPtr hong_he() { return load_model(bundled_model("hong_he.xml")); }

const double* wing_telemetry(const Simulation& sim) {
  for (const auto& s : sim.layout().slots())
    if (s.owner == "wing_aero.telemetry") return sim.data()->userdata + s.offset;
  throw std::runtime_error("no wing_aero telemetry");
}

double elevon_value(const Simulation& sim, int j, int what) {
  return wing_telemetry(sim)[WingAeroTelemetry::kElevon + WingAeroTelemetry::kElevonSize * j + what];
}

// Hong He held by the weld at p_W (tail down), rotors trimmed to hover thrust.
class HeldAircraft {
 public:
  explicit HeldAircraft(const double p_W[3], ModelPtr m = hong_he()) : sim_(std::move(m)) {
    hold_airframe(sim_.mutable_model(), sim_.data(), p_W, kTailDown);
    tel_ = wing_telemetry(sim_);
  }
  Simulation& sim() { return sim_; }
  void run(double seconds) {
    const int n = static_cast<int>(std::lround(seconds / sim_.model()->opt.timestep));
    for (int k = 0; k < n; ++k) sim_.step();
  }
  // Throttle iteration on the rotor thrust (both rotors), as the stand does.
  void trim_hover() {
    double u = 0.55;
    for (int it = 0; it < 4; ++it) {
      for (int i = 0; i < sim_.n_rotors(); ++i) sim_.set_throttle(i, u);
      run(it == 0 ? 0.3 : 0.15);
      const double t = sim_.rotor_aero().telemetry(sim_.data(), 0)[RotorAeroTelemetry::kThrust];
      u *= std::sqrt(kHoverThrust / std::max(t, 0.5));
    }
    for (int i = 0; i < sim_.n_rotors(); ++i) sim_.set_throttle(i, u);
    run(0.15);
  }
  // Body moment of all strips about the centre of mass (N m, body frame).
  double moment(int axis) const { return tel_[WingAeroTelemetry::kMoment + axis]; }
  double force(int axis) const { return tel_[WingAeroTelemetry::kForce + axis]; }
  double hinge_angle(int j) const {
    return sim_.data()->qpos[sim_.model()->jnt_qposadr[mj_name2id(sim_.model(), mjOBJ_JOINT,
                                                                   ("elevon" + std::to_string(j + 1) + "_hinge").c_str())]];
  }
  // Moment change when the elevons go to (d1, d2) from zero, per radian of mean actual
  // |deflection|; elevons back to zero afterwards.
  struct Effectiveness { double pitch, yaw; };
  Effectiveness deflect(double d1, double d2) {
    sim_.set_servo(0, 0);
    sim_.set_servo(1, 0);
    run(0.08);
    const double my0 = moment(1), mz0 = moment(2);
    sim_.set_servo(0, d1);
    sim_.set_servo(1, d2);
    run(0.1);  // 50 Hz frame + slew at 750 deg/s + hinge settling
    const double actual = 0.5 * (std::fabs(hinge_angle(0)) + std::fabs(hinge_angle(1)));
    const Effectiveness e{(moment(1) - my0) / actual, (moment(2) - mz0) / actual};
    sim_.set_servo(0, 0);
    sim_.set_servo(1, 0);
    return e;
  }

 private:
  Simulation sim_;
  const double* tel_;
};

// ------------------------------------------------------------------------------ polar

TEST(PhysicsWingAero, FullRangePolarIsAFlatPlateWithSymmetricLiftAndDrag) {
  ModelPtr m = hong_he();
  for (const char* surface : {"wing_aero.wing", "wing_aero.canard", "wing_aero.elevon"}) {
    SCOPED_TRACE(surface);
    const AirfoilPolarParams p = AirfoilPolarParams::from_model(m.get(), surface);
    ASSERT_EQ(p.cl0, 0.0);  // symmetric sections
    const AirfoilPolarTable table(p);
    double prev_cl = table(-M_PI).cl;
    for (double a = -M_PI; a <= M_PI; a += 0.25 * kDeg) {
      const LiftDrag ld = airfoil_polar(p, a), mirror = airfoil_polar(p, -a);
      EXPECT_NEAR(ld.cl, -mirror.cl, 1e-12);  // lift odd in alpha
      EXPECT_NEAR(ld.cd, mirror.cd, 1e-12);   // drag even
      EXPECT_GT(ld.cd, 0.0);
      // Beyond stall: flat plate, antisymmetric about 90 deg (a plate has no leading edge).
      if (std::fabs(a) > p.alpha_stall_rad + 10 * p.stall_width_rad &&
          std::fabs(a) < M_PI - p.alpha_stall_rad - 10 * p.stall_width_rad) {
        const LiftDrag back = airfoil_polar(p, (a > 0 ? M_PI : -M_PI) - a);
        EXPECT_NEAR(ld.cl, -back.cl, 2e-3);
        EXPECT_NEAR(ld.cd, back.cd, 2e-3);
      }
      // The table the strips use follows the analytic polar and is continuous.
      const LiftDrag t = table(a);
      EXPECT_NEAR(t.cl, ld.cl, 2e-3);
      EXPECT_LT(std::fabs(t.cl - prev_cl), 0.04);  // 0.25 deg steps: no jumps
      prev_cl = t.cl;
    }
    // At 90 deg a plate (the attached branch's residual weight is < 1e-5 there).
    EXPECT_NEAR(airfoil_polar(p, M_PI / 2).cl, 0.0, 1e-4);
    EXPECT_NEAR(airfoil_polar(p, M_PI / 2).cd, p.cd0 + p.cd90, 1e-4);
    EXPECT_NEAR(airfoil_polar(p, M_PI).cl, 0.0, 1e-9);
    if (45 * kDeg > p.alpha_stall_rad + 10 * p.stall_width_rad) {  // plate normal force at 45 deg
      EXPECT_NEAR(airfoil_polar(p, 45 * kDeg).cl, 0.5 * p.cd90, 1e-3);
    }
  }
}

TEST(PhysicsWingAero, ViternaPostStallMeetsTheAttachedPolarAtStallAndThePlateAt90Deg) {
  ModelPtr m = hong_he();
  for (const char* surface : {"wing_aero.wing", "wing_aero.canard", "wing_aero.elevon"}) {
    SCOPED_TRACE(surface);
    AirfoilPolarParams plate = AirfoilPolarParams::from_model(m.get(), surface);
    plate.cl0 = 0.05;  // a cambered section too: each side meets its own stall point
    AirfoilPolarParams viterna = plate;
    viterna.viterna = true;
    // Separated branch alone (stall width -> 0 makes the blend a step at stall).
    plate.stall_width_rad = viterna.stall_width_rad = 1e-6;
    for (const double side : {1.0, -1.0}) {
      const double as = side * viterna.alpha_stall_rad, eps = side * 1e-5;
      const LiftDrag before = airfoil_polar(viterna, as - eps), after = airfoil_polar(viterna, as + eps);
      EXPECT_NEAR(after.cl, before.cl, 1e-3);  // continuous: no drop to the plate's lift
      EXPECT_NEAR(after.cd, before.cd, 1e-3);
      EXPECT_GT(std::fabs(after.cl - airfoil_polar(plate, as + eps).cl), 0.1);  // the plate drops
    }
    // Between stall and 90 deg the plateau lies above the plate; at 90 deg and in reversed
    // flow it is the plate.
    for (double a = viterna.alpha_stall_rad + 1e-3; a < 80 * kDeg; a += 1 * kDeg)
      EXPECT_GT(airfoil_polar(viterna, a).cl, airfoil_polar(plate, a).cl) << a / kDeg;
    for (const double a : {90 * kDeg, 120 * kDeg, -150 * kDeg, 179 * kDeg}) {
      EXPECT_NEAR(airfoil_polar(viterna, a).cl, airfoil_polar(plate, a).cl, 1e-9) << a / kDeg;
      EXPECT_NEAR(airfoil_polar(viterna, a).cd, airfoil_polar(plate, a).cd, 1e-9) << a / kDeg;
    }
  }
}

TEST(PhysicsWingAero, FastAtan2IsWithinFifteenMicroradiansOnTheWholeCircle) {
  double worst = 0;
  for (double a = -M_PI; a <= M_PI; a += 0.001)
    for (double r : {1e-3, 1.0, 37.0}) {
      const double y = r * std::sin(a), x = r * std::cos(a);
      worst = std::max(worst, std::fabs(fast_atan2(y, x) - std::atan2(y, x)));
    }
  EXPECT_LT(worst, 1.5e-5);  // A&S 4.4.49: 1e-5 with its 7-digit coefficients
  EXPECT_EQ(fast_atan2(0.0, 0.0), 0.0);
  EXPECT_NEAR(fast_atan2(0.0, -1.0), M_PI, 1e-12);
}

// --------------------------------------------------------------------- strip geometry

TEST(PhysicsWingAero, StripsCoverTheSurfacesOfTheModel) {
  ModelPtr m = hong_he();
  Simulation sim(std::move(m));
  // A second instance of the effect on the same model has the same strips.
  StateLayout layout;
  const WingAero aero(sim.model(), layout, &sim.rotor_aero());
  double area[3] = {0, 0, 0};
  int count[3] = {0, 0, 0};
  for (const AeroStrip& s : aero.strips()) {
    area[static_cast<int>(s.surface)] += s.width_m * s.chord_m;
    ++count[static_cast<int>(s.surface)];
  }
  EXPECT_EQ(count[0], 24);
  EXPECT_EQ(count[1], 10);
  EXPECT_EQ(count[2], 8);
  EXPECT_NEAR(area[0], 1.07 * 0.22, 1e-12);
  EXPECT_NEAR(area[1], 0.50 * 0.10, 1e-12);
  EXPECT_NEAR(area[2], 2 * 0.20 * 0.06, 1e-12);
  // Wing strips ahead of the elevons carry the flap carry-over; their overlaps add up to
  // the elevons' span.
  double overlap = 0;
  for (const AeroStrip& s : aero.strips())
    if (s.flap_elevon >= 0) overlap += s.flap_overlap * s.width_m;
  EXPECT_NEAR(overlap, 2 * 0.20, 1e-12);
}

TEST(PhysicsWingAero, RejectsGeometryThatDisagreesWithTheAirframeGeoms) {
  ModelPtr m = hong_he();
  set_param(m.get(), "wing_aero.wing.chord", {0.20});
  try {
    Simulation sim(std::move(m));
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("main_wing"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wing_aero.wing.chord"), std::string::npos) << e.what();
  }
}

// ------------------------------------------------------------------ finite-wing lift

TEST(PhysicsWingAero, UniformFlowAtSmallAlphaGivesFiniteWingLift) {
  // Aircraft held in still air with the body axes along the world's, wind from nose to tail
  // (+z body) at alpha = 2 deg; rotors off and no slipstream: pure strip theory.
  ModelPtr m = hong_he();
  set_param(m.get(), "propwash.enabled", {0});
  set_param(m.get(), "blade_element.enabled", {0});
  Simulation sim(std::move(m));
  const double p[3] = {0, 0, 3}, q[4] = {1, 0, 0, 0};
  hold_airframe(sim.mutable_model(), sim.data(), p, q);
  const double V = 10.0, alpha = 2 * kDeg, rho = 1.225;
  UniformWind wind({-V * std::sin(alpha), 0, V * std::cos(alpha)});
  sim.set_wind(&wind);
  for (int k = 0; k < 20; ++k) sim.step();
  const double* t = wing_telemetry(sim);
  StateLayout layout;
  const WingAero aero(sim.model(), layout, &sim.rotor_aero());
  // Lift: perpendicular to the wind in the x-z plane, towards -x for positive alpha.
  const double lift = -(t[0] * std::cos(alpha) + t[2] * std::sin(alpha));
  const double drag = -t[0] * std::sin(alpha) + t[2] * std::cos(alpha);
  const double q_inf = 0.5 * rho * V * V;
  auto slope = [&](const char* s, AeroSurface surf) {
    const double a0 = param(sim.model(), std::string("wing_aero.") + s + ".cl_alpha");
    const double ar = param(sim.model(), std::string("wing_aero.") + s + ".aspect_ratio");
    const double e = param(sim.model(), std::string("wing_aero.") + s + ".oswald");
    const double a3 = a0 / (1 + a0 / (M_PI * e * ar));  // lifting-line theory
    EXPECT_NEAR(aero.lift_slope(surf), a3, 1e-12);
    return a3;
  };
  const double expected = q_inf * alpha *
                          (1.07 * 0.22 * slope("wing", AeroSurface::kWing) +
                           0.50 * 0.10 * slope("canard", AeroSurface::kCanard) +
                           2 * 0.20 * 0.06 * slope("elevon", AeroSurface::kElevon));
  // 3 %: the stall blend of the full-range polar already takes ~1-2 % at 2 deg.
  EXPECT_NEAR(lift, expected, 0.03 * expected) << "lift " << lift << " N, expected " << expected << " N";
  EXPECT_LT(lift, expected);
  // Drag: profile + induced, of the order of q S cd0.
  EXPECT_GT(drag, q_inf * (1.07 * 0.22 * 0.02));
  EXPECT_LT(drag, 2.0 * q_inf * (1.07 * 0.22 * 0.02 + 0.05 * 0.025 + 0.024 * 0.03));
  EXPECT_NEAR(t[1], 0.0, 1e-9);  // symmetric: no side force
  EXPECT_NEAR(t[3], 0.0, 1e-9);  // no roll
  EXPECT_NEAR(t[5], 0.0, 1e-9);  // no yaw
}

TEST(PhysicsWingAero, BroadsideWindActsAtMidChord) {
  // Wind normal to the wing (+x body): every strip is a flat plate at 90 deg, its centre of
  // pressure at mid-chord. Rotors off, no slipstream.
  ModelPtr m = hong_he();
  set_param(m.get(), "blade_element.enabled", {0});
  Simulation sim(std::move(m));
  const double p[3] = {0, 0, 3}, q[4] = {1, 0, 0, 0};
  hold_airframe(sim.mutable_model(), sim.data(), p, q);
  UniformWind wind({4.5, 0, 0});
  sim.set_wind(&wind);
  for (int k = 0; k < 20; ++k) sim.step();
  const double* t = wing_telemetry(sim);
  const double q_inf = 0.5 * 1.225 * 4.5 * 4.5;
  const double s_w = 1.07 * 0.22, s_c = 0.5 * 0.1, s_e = 2 * 0.2 * 0.06;
  const double cn = 1.2 + 0.02;  // cd90 + cd0 (all three surfaces: cd90 1.2; cd0 0.02-0.03)
  EXPECT_NEAR(t[0], q_inf * cn * (s_w + s_c + s_e), 0.01 * q_inf * cn * (s_w + s_c + s_e));
  // Moment arm of the total: area-weighted mid-chord z (wing 0.12, canard -0.125, elevons 0.26).
  const double z_cp = (s_w * 0.12 + s_c * -0.125 + s_e * 0.26) / (s_w + s_c + s_e);
  EXPECT_NEAR(t[4] / t[0], z_cp, 0.002);
  const AirfoilPolarParams pp = AirfoilPolarParams::from_model(sim.model(), "wing_aero.wing");
  const CentreOfPressureTable cop(pp);
  EXPECT_NEAR(cop(0.0), 0.25, 1e-3);  // quarter chord (1 % stall-blend weight at 0 deg)
  EXPECT_NEAR(cop(M_PI / 2), 0.5, 1e-4);
  EXPECT_NEAR(cop(-M_PI / 2), 0.5, 1e-4);
  EXPECT_GT(cop(M_PI - 0.01), 0.6);  // reversed flow: towards the trailing edge's quarter
}

// ------------------------------------------------------------------------ propwash laws

TEST(PhysicsPropwash, SlipstreamDevelopsFromViAtTheDiscToTwiceViContracted) {
  PropwashParams p;
  const double vi = 6.3, R = 0.19;
  EXPECT_NEAR(slipstream_increment(p, vi, R, 0.0), vi, 1e-12);
  EXPECT_NEAR(slipstream_increment(p, vi, R, 100 * R), 2 * vi, 1e-3);
  EXPECT_NEAR(slipstream_increment(p, vi, R, R), vi * (1 + 1 / std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(slipstream_radius(p, vi, 0.0, R, 0.0), R, 1e-12);
  EXPECT_NEAR(slipstream_radius(p, vi, 0.0, R, 100 * R), R / std::sqrt(2.0), 1e-4);
  // With an axial free stream the tube contracts less (continuity).
  EXPECT_GT(slipstream_radius(p, vi, 8.0, R, 2 * R), slipstream_radius(p, vi, 0.0, R, 2 * R));
  // Upstream: inflow decays, faded out beyond upstream_extent R.
  EXPECT_LT(slipstream_increment(p, vi, R, -0.5 * R), vi);
  EXPECT_EQ(slipstream_increment(p, vi, R, -p.upstream_extent * R - 1e-6), 0.0);
  // Fully contracted model: 2 v_i at R/sqrt2 from the disc on, nothing upstream.
  PropwashParams full = p;
  full.contraction_model = 2;
  EXPECT_EQ(slipstream_increment(full, vi, R, 0.01), 2 * vi);
  EXPECT_NEAR(slipstream_radius(full, vi, 0.0, R, 0.01), R / std::sqrt(2.0), 1e-12);
  EXPECT_EQ(slipstream_increment(full, vi, R, -0.01), 0.0);
}

TEST(PhysicsPropwash, ImmersedFractionIsSmoothAcrossTheSlipstreamEdge) {
  PropwashParams p;
  p.swirl = 0;
  const double hub[3] = {0, 0, 0}, axis[3] = {0, 0, 1}, u[3] = {0, 0, 0}, normal[3] = {1, 0, 0};
  const SlipstreamTube tube = make_slipstream_tube(p, hub, axis, 0.19, 6.3, u, normal, 1.0, 0.22, 1.225);
  const double s = 0.28;  // elevon quarter chord behind the disc
  const double r = slipstream_radius(p, 6.3, 0.0, 0.19, s);
  const double span[3] = {0, 1, 0};
  const double w = 0.05;
  double prev = 1.0, max_step = 0.0;
  for (double y = 0.0; y < 0.4; y += 0.001) {
    const double pt[3] = {0, y, -s};
    const SlipstreamSample smp = sample_slipstream(p, tube, pt, span, w);
    EXPECT_LE(smp.fraction, prev + 1e-12);  // monotone outwards
    max_step = std::max(max_step, prev - smp.fraction);
    prev = smp.fraction;
    if (y < r - 0.1) {
      EXPECT_NEAR(smp.fraction, 1.0, 1e-12);
      EXPECT_NEAR(smp.dv_W[2], -slipstream_increment(p, 6.3, 0.19, s), 1e-12);  // along -thrust
    }
    if (y > r + 0.1) {
      EXPECT_EQ(smp.fraction, 0.0);
    }
  }
  EXPECT_LT(max_step, 0.02);  // no jump at the edge
  const double edge[3] = {0, r, -s};
  EXPECT_NEAR(sample_slipstream(p, tube, edge, span, w).fraction, 0.5, 0.02);
  // A strip wider than the tube, centred on it: the tube's chord over the strip's width.
  const double centre[3] = {0, 0, -s};
  EXPECT_NEAR(sample_slipstream(p, tube, centre, span, 1.0).fraction, 2 * r / 1.0, 1e-9);
  // Upstream of the disc at 2 R: outside the inflow region.
  const double ahead[3] = {0, 0, 0.4};
  EXPECT_EQ(sample_slipstream(p, tube, ahead, span, w).fraction, 0.0);
}

// Two tubes seen by one strip: the fractions add (capped at 1) and the increments are averaged
// with them as weights; one tube alone is its own sample.
TEST(PhysicsPropwash, OverlappingSlipstreamsAverageTheirIncrements) {
  PropwashParams p;
  p.swirl = 0;
  const double axis[3] = {0, 0, 1}, u[3] = {0, 0, 0}, normal[3] = {1, 0, 0}, span[3] = {0, 1, 0};
  const double hub_a[3] = {0, -0.05, 0}, hub_b[3] = {0, 0.05, 0};
  RotorSlipstreams two;
  two.tubes[0] = make_slipstream_tube(p, hub_a, axis, 0.19, 6.0, u, normal, 1.0, 0.2, 1.225);
  two.tubes[1] = make_slipstream_tube(p, hub_b, axis, 0.19, 3.0, u, normal, -1.0, 0.1, 1.225);
  two.count = 2;
  const double pt[3] = {0, 0.02, -0.28};
  const SlipstreamSample a = sample_slipstream(p, two.tubes[0], pt, span, 0.05);
  const SlipstreamSample b = sample_slipstream(p, two.tubes[1], pt, span, 0.05);
  ASSERT_GT(a.fraction, 0.0);
  ASSERT_GT(b.fraction, 0.0);
  const SlipstreamSample both = two.sample(p, pt, span, 0.05, true);
  EXPECT_NEAR(both.fraction, std::min(1.0, a.fraction + b.fraction), 1e-15);
  EXPECT_NEAR(both.dv_W[2], (a.fraction * a.dv_W[2] + b.fraction * b.dv_W[2]) / (a.fraction + b.fraction), 1e-12);
  RotorSlipstreams one = two;
  one.count = 1;
  const SlipstreamSample alone = one.sample(p, pt, span, 0.05, true);
  EXPECT_EQ(alone.fraction, a.fraction);
  EXPECT_EQ(alone.dv_W[2], a.dv_W[2]);
}

TEST(PhysicsPropwash, SwirlTurnsWithTheRotorAndCrossFlowSkewsTheTube) {
  PropwashParams p;
  const double hub[3] = {0, 0, 0}, axis[3] = {0, 0, 1}, still[3] = {0, 0, 0}, normal[3] = {1, 0, 0};
  const SlipstreamTube ccw = make_slipstream_tube(p, hub, axis, 0.19, 6.3, still, normal, 1.0, 0.22, 1.225);
  // v_theta = swirl * 3 Q / (2 pi rho v_i R^3) at the disc.
  EXPECT_NEAR(ccw.swirl_m_s, p.swirl * 3 * 0.22 / (2 * M_PI * 1.225 * 6.3 * std::pow(0.19, 3)), 1e-12);
  const double span[3] = {0, 1, 0};
  const double pt[3] = {0, 0.08, -0.2};
  const SlipstreamSample a = sample_slipstream(p, ccw, pt, span, 0.02);
  // Counter-clockwise about +z seen from the thrust side: at +y the air moves towards -x.
  EXPECT_LT(a.dv_W[0], -0.1);
  EXPECT_EQ(sample_slipstream(p, ccw, pt, span, 0.02, false).dv_W[0], 0.0);
  // A cross wind along y (in the wing plane) moves the slipstream downwind with distance.
  const double wind_y[3] = {0, 3.0, 0};
  const SlipstreamTube skewed = make_slipstream_tube(p, hub, axis, 0.19, 6.3, wind_y, normal, 1.0, 0.22, 1.225);
  const double downwind[3] = {0, 0.25, -0.3}, upwind[3] = {0, -0.25, -0.3};
  EXPECT_GT(sample_slipstream(p, skewed, downwind, span, 0.02).fraction,
            sample_slipstream(p, skewed, upwind, span, 0.02).fraction);
  // A cross wind normal to the wing does not skew it (the wing guides the slipstream).
  const double wind_x[3] = {3.0, 0, 0};
  const SlipstreamTube guided = make_slipstream_tube(p, hub, axis, 0.19, 6.3, wind_x, normal, 1.0, 0.22, 1.225);
  EXPECT_EQ(guided.skew_W[0], 0.0);
}

// ------------------------------------------------------------- elevon effectiveness

TEST(PhysicsPropwash, ElevonMomentInHoverScalesWithDeflectionAndNeedsTheSlipstream) {
  const double p_air[3] = {0, 0, 2.0};  // elevons 4.5 D above the floor: no ground effect
  HeldAircraft air(p_air);
  air.trim_hover();
  EXPECT_NEAR(elevon_value(air.sim(), 0, WingAeroTelemetry::kGroundFactor), 1.0, 1e-4);
  const auto sym5 = air.deflect(5 * kDeg, 5 * kDeg), sym10 = air.deflect(10 * kDeg, 10 * kDeg);
  const auto dif5 = air.deflect(5 * kDeg, -5 * kDeg), dif10 = air.deflect(10 * kDeg, -10 * kDeg);
  RecordProperty("Ke_pitch_sym_Nm_per_rad", std::to_string(sym5.pitch));
  RecordProperty("Ke_yaw_diff_Nm_per_rad", std::to_string(dif5.yaw));
  std::printf("  K_e hover (both elevons, per rad of deflection): pitch %.3f / %.3f (5 / 10 deg), "
              "yaw %.3f / %.3f N m/rad\n", sym5.pitch, sym10.pitch, dif5.yaw, dif10.yaw);
  // Signs (docs/airframe.md): positive deflection of both -> -tau_y; elevon1 +, elevon2 - -> +tau_z.
  EXPECT_LT(sym5.pitch, -1.0);
  EXPECT_GT(dif5.yaw, 1.5);
  // Linear in deflection up to 10 deg (the moment per radian changes by < 10 %)...
  EXPECT_NEAR(sym10.pitch, sym5.pitch, 0.1 * std::fabs(sym5.pitch));
  EXPECT_NEAR(dif10.yaw, dif5.yaw, 0.1 * dif5.yaw);
  // ... and decoupled: symmetric deflection makes no yaw (mirror symmetry), differential
  // only a second-order pitch (the flap carry-over on wing strips in the swirl: drag ~ alpha^2).
  EXPECT_LT(std::fabs(sym5.yaw), 1e-3 * std::fabs(sym5.pitch));
  EXPECT_LT(std::fabs(dif5.pitch), 0.05 * dif5.yaw);
  // Without the slipstream the held aircraft in still air has no elevon authority at all.
  ModelPtr m = hong_he();
  set_param(m.get(), "propwash.enabled", {0});
  HeldAircraft dry(p_air, std::move(m));
  dry.trim_hover();
  const auto dry5 = dry.deflect(10 * kDeg, -10 * kDeg);
  EXPECT_LT(std::fabs(dry5.yaw), 1e-3 * dif5.yaw);
  EXPECT_LT(std::fabs(dry.deflect(10 * kDeg, 10 * kDeg).pitch), 1e-3 * std::fabs(sym5.pitch));
}

TEST(PhysicsPropwash, ElevonForceStaysBelowTheSlipstreamMomentum) {
  // A flap can at most turn the slipstream through its own deflection: F < T sin(delta).
  const double p_air[3] = {0, 0, 2.0};
  HeldAircraft air(p_air);
  air.trim_hover();
  air.run(0.05);
  const double fx0 = air.force(0);
  air.sim().set_servo(0, 10 * kDeg);
  air.sim().set_servo(1, 10 * kDeg);
  air.run(0.1);
  const double dfx = std::fabs(air.force(0) - fx0);
  const double thrust = air.sim().rotor_aero().telemetry(air.sim().data(), 0)[RotorAeroTelemetry::kThrust] +
                        air.sim().rotor_aero().telemetry(air.sim().data(), 1)[RotorAeroTelemetry::kThrust];
  EXPECT_GT(dfx, 0.2 * thrust * std::sin(10 * kDeg));
  EXPECT_LT(dfx, thrust * std::sin(10 * kDeg));
  // The hinge moment loads the servo: trailing edge pushed back towards neutral.
  EXPECT_LT(elevon_value(air.sim(), 0, WingAeroTelemetry::kHingeMoment), -1e-3);
}

// ------------------------------------------------------------- elevon ground effect

TEST(PhysicsElevonGroundEffect, FactorLaw) {
  // k(h) = 1 - k0 + k0 <min(1, h/h0)^2>, averaged over the chord [h_te, h_hinge].
  const double h0 = 0.87;
  EXPECT_EQ(elevon_ground_factor(-1.0, -1.0, 1.0, h0), 1.0);         // no surface below
  EXPECT_NEAR(elevon_ground_factor(1.0, 1.2, 1.0, h0), 1.0, 1e-12);  // above the impingement zone
  EXPECT_NEAR(elevon_ground_factor(0.5 * h0, 0.5 * h0, 1.0, h0), 0.25, 1e-12);  // point limit
  EXPECT_NEAR(elevon_ground_factor(0.0, h0, 1.0, h0), 1.0 / 3, 1e-12);          // wall to zone top
  EXPECT_NEAR(elevon_ground_factor(0.0, 0.0, 1.0, h0), 0.0, 1e-12);             // at the wall: nothing
  EXPECT_NEAR(elevon_ground_factor(0.0, 0.0, 0.6, h0), 0.4, 1e-12);             // a wall-jet residue
  // Equivalence with a numerical average (midpoint rule) across the zone's top.
  for (const auto& [lo, hi] : {std::pair{0.13, 0.29}, std::pair{0.7, 1.1}, std::pair{0.0, 2.0}}) {
    const int n = 20000;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double r = std::min(1.0, (lo + (i + 0.5) * (hi - lo) / n) / h0);
      sum += r * r;
    }
    EXPECT_NEAR(elevon_ground_factor(lo, hi, 1.0, h0), sum / n, 1e-7) << lo << " .. " << hi;
    EXPECT_NEAR(elevon_ground_factor(lo, hi, 0.6, h0), 0.4 + 0.6 * sum / n, 1e-7) << lo << " .. " << hi;
  }
  // Rises monotonically with height for a fixed chord, and reaches 1 once the whole chord is out
  // of the zone.
  double prev = -1;
  for (double h = 0; h < h0; h += 0.01) {
    const double g = elevon_ground_factor(h, h + 0.16, 1.0, h0);
    EXPECT_GT(g, prev);
    EXPECT_LT(g, 1.0);
    prev = g;
  }
  EXPECT_NEAR(elevon_ground_factor(h0, h0 + 0.16, 1.0, h0), 1.0, 1e-12);
}

TEST(PhysicsElevonGroundEffect, ElevonMomentStandingDropsByTheModelledFactorAgainstAPedestal) {
  // Standing on the gear (elevon trailing edges 5 cm above the floor) vs 0.30 m higher with
  // the floor below (a pedestal that leaves the slipstreams free).
  const double stand[3] = {0, 0, 0.34}, lifted[3] = {0, 0, 0.64};
  HeldAircraft a(stand), b(lifted);
  a.trim_hover();
  b.trim_hover();
  const double hd_a = elevon_value(a.sim(), 0, WingAeroTelemetry::kHeightOverD);
  const double hd_b = elevon_value(b.sim(), 0, WingAeroTelemetry::kHeightOverD);
  EXPECT_NEAR(hd_a, 0.05 / 0.38, 0.003);
  EXPECT_NEAR(hd_b, 0.35 / 0.38, 0.003);
  // Hinge one elevon chord (0.06 m) above the trailing edge: the slipstream runs along the chord.
  const double k0 = param(a.sim().model(), "elevon_ground_effect.k");
  const double h0 = param(a.sim().model(), "elevon_ground_effect.h0");
  const double chord_d = param(a.sim().model(), "wing_aero.elevon.chord") / 0.38;
  const double ka = elevon_ground_factor(hd_a, hd_a + chord_d, k0, h0);
  const double kb = elevon_ground_factor(hd_b, hd_b + chord_d, k0, h0);
  EXPECT_NEAR(elevon_value(a.sim(), 1, WingAeroTelemetry::kGroundFactor), ka, 1e-3);
  const auto ea = a.deflect(8 * kDeg, 8 * kDeg), eb = b.deflect(8 * kDeg, 8 * kDeg);
  const auto ya = a.deflect(8 * kDeg, -8 * kDeg), yb = b.deflect(8 * kDeg, -8 * kDeg);
  std::printf("  elevon ground effect: k = %.3f standing (h/D %.3f), %.3f lifted (h/D %.3f); "
              "pitch K_e %.3f vs %.3f, yaw K_e %.3f vs %.3f N m/rad (ratios %.3f, %.3f)\n",
              ka, hd_a, kb, hd_b, ea.pitch, eb.pitch, ya.yaw, yb.yaw, ea.pitch / eb.pitch, ya.yaw / yb.yaw);
  RecordProperty("elevon_moment_ratio_standing_vs_pedestal", std::to_string(ea.pitch / eb.pitch));
  // Both the elevons' own slipstream load and their carry-over scale with k: the moment
  // ratio is the factor ratio (within 5 % of it: v_i differs by the rotor ground effect; 2 %
  // measured).
  EXPECT_NEAR(ea.pitch / eb.pitch, ka / kb, 0.05 * ka / kb);
  EXPECT_NEAR(ya.yaw / yb.yaw, ka / kb, 0.05 * ka / kb);
  EXPECT_LT(ka / kb, 0.5);
  // Switched off: the same moment at both heights.
  ModelPtr m = hong_he();
  set_param(m.get(), "elevon_ground_effect.enabled", {0});
  HeldAircraft c(stand, std::move(m));
  c.trim_hover();
  EXPECT_EQ(elevon_value(c.sim(), 0, WingAeroTelemetry::kGroundFactor), 1.0);
  const auto ec = c.deflect(8 * kDeg, 8 * kDeg);
  EXPECT_NEAR(ec.pitch / eb.pitch, 1.0 / kb, 0.03);
}

TEST(PhysicsElevonGroundEffect, GroundPitchDisturbanceActsOnlyNearTheGroundAndOnlyWhenOn) {
  auto moment_at = [](double z, bool on) {
    ModelPtr m = hong_he();
    set_param(m.get(), "ground_pitch_disturbance.enabled", {on ? 1.0 : 0.0});
    const double p[3] = {0, 0, z};
    HeldAircraft a(p, std::move(m));
    for (int i = 0; i < 2; ++i) a.sim().set_throttle(i, 0.55);
    a.run(0.3);
    const double* R = a.sim().data()->xmat + 9 * mj_name2id(a.sim().model(), mjOBJ_BODY, "airframe");
    const double* xfrc = a.sim().data()->xfrc_applied + 6 * mj_name2id(a.sim().model(), mjOBJ_BODY, "airframe");
    // The effect's torque about body y, from what it left in xfrc_applied minus wing_aero's
    // share (the wing applies forces too): compare on/off instead.
    return xfrc[3] * R[1] + xfrc[4] * R[4] + xfrc[5] * R[7];
  };
  const double on_ground = moment_at(0.34, true) - moment_at(0.34, false);
  const double thrust_d = 2 * kHoverThrust * 0.38 * 0.01;  // moment_coeff 0.01 at ~hover thrust
  EXPECT_GT(on_ground, 0.2 * thrust_d);
  EXPECT_LT(on_ground, 1.5 * thrust_d);
  EXPECT_NEAR(moment_at(2.0, true) - moment_at(2.0, false), 0.0, 1e-3 * thrust_d);
}

TEST(PhysicsWingAero, HeldForcesBetweenEvaluationsMatchEvaluatingEveryStep) {
  // Free flight from hover with a differential elevon step: the default 2 kHz evaluation
  // against every physics step.
  auto fly = [](double update_hz) {
    ModelPtr m = hong_he();
    set_param(m.get(), "wing_aero.update_hz", {update_hz});
    const double p[3] = {0, 0, 2.0};
    HeldAircraft a(p, std::move(m));
    a.trim_hover();
    a.sim().set_servo(0, 10 * kDeg);
    a.sim().set_servo(1, -10 * kDeg);
    a.run(0.1);
    const double m_held = a.moment(2);
    release_airframe(a.sim().mutable_model());
    a.run(0.25);
    const double* w = a.sim().data()->qvel + 3;  // free joint angular velocity (body frame)
    return std::array<double, 3>{m_held, w[2], a.sim().data()->qpos[2]};
  };
  const auto every = fly(1e4), held = fly(2000);
  EXPECT_NEAR(held[0], every[0], 5e-3 * std::fabs(every[0]));
  EXPECT_GT(std::fabs(every[1]), 0.2);  // the yaw step really turns the aircraft
  EXPECT_NEAR(held[1], every[1], 0.01 * std::fabs(every[1]));
  EXPECT_NEAR(held[2], every[2], 1e-3);
}

// ------------------------------------------------------------------- switching off

TEST(PhysicsWingAero, TurningEachEffectOffRemovesItsForce) {
  const double p_air[3] = {0, 0, 2.0};
  FanWind fans({calibrated_fan_jet({-1.0, 0, 1.88}, {1, 0, 0})});
  auto run = [&](const char* off) {
    ModelPtr m = hong_he();
    // The other loads on the airframe.
    for (const char* other : {"ground_pitch_disturbance.enabled", "body_aero.enabled"}) set_param(m.get(), other, {0});
    if (off) set_param(m.get(), off, {0});
    HeldAircraft a(p_air, std::move(m));
    a.sim().set_wind(&fans);
    for (int i = 0; i < 2; ++i) a.sim().set_throttle(i, 0.55);
    a.run(0.3);
    const mjModel* mm = a.sim().model();
    const mjData* d = a.sim().data();
    double wing_bodies = 0;
    for (const char* b : {"airframe", "elevon1", "elevon2"}) {
      const double* x = d->xfrc_applied + 6 * mj_name2id(mm, mjOBJ_BODY, b);
      for (int i = 0; i < 6; ++i) wing_bodies += std::fabs(x[i]);
    }
    return std::make_pair(wing_bodies, std::fabs(a.force(0)));
  };
  const auto on = run(nullptr);
  EXPECT_GT(on.first, 1.0);
  EXPECT_GT(on.second, 1.0);  // the fan pushes the wing along +x
  EXPECT_EQ(run("wing_aero.enabled").first, 0.0);  // nothing else loads these bodies
  // Propwash off in still air: a held aircraft's strips see no flow at all.
  {
    ModelPtr m = hong_he();
    set_param(m.get(), "propwash.enabled", {0});
    HeldAircraft a(p_air, std::move(m));
    for (int i = 0; i < 2; ++i) a.sim().set_throttle(i, 0.55);
    a.run(0.3);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a.force(i), 0.0, 1e-6);  // only the weld's micro-motion
  }
}

// Jet-boundary relief scales only the flow angle's share of the immersed lift: in still air
// (slipstream along the chord) the elevons' effectiveness, which the mixers' K_e comes from,
// is the same with any factor (up to the swirl's share); a cross-flow through the slipstream loads the wing less.
TEST(PhysicsWingAero, JetLiftFactorKeepsElevonEffectivenessAndRelievesCrossFlowLift) {
  const double p_air[3] = {0, 0, 2.0};
  auto held = [&](double factor) {
    ModelPtr m = hong_he();
    set_param(m.get(), "propwash.jet_lift_factor", {factor});
    auto a = std::make_unique<HeldAircraft>(p_air, std::move(m));
    a->trim_hover();
    return a;
  };
  auto full = held(1.0), relieved = held(0.5);
  const auto e_full = full->deflect(0.1, -0.1), e_relieved = relieved->deflect(0.1, -0.1);
  // 1.0 % apart (measured): the swirl's flow angle on the wing strips is relieved too.
  EXPECT_NEAR(e_relieved.yaw, e_full.yaw, 0.02 * std::fabs(e_full.yaw));
  EXPECT_GT(std::fabs(e_full.yaw), 1.0);
  FanWind fans({calibrated_fan_jet({-1.0, 0, 1.88}, {1, 0, 0})});
  double force[2];
  int i = 0;
  for (auto* a : {full.get(), relieved.get()}) {
    a->sim().set_wind(&fans);
    a->run(0.3);
    force[i++] = a->force(0);
  }
  EXPECT_GT(force[1], 0.2 * force[0]);  // broadside drag and the outer wing remain
  EXPECT_LT(force[1], 0.9 * force[0]);
}

// ------------------------------------------------------------- flap section load share

TEST(PhysicsFlapLoadShare, ThinAirfoilShareMatchesTheIntegratedLoad) {
  // dp ~ sqrt((1 - x) / x) (flat plate at incidence): the aft 21 % carries 4.5 % of the lift.
  const double x_h = 0.22 / 0.28;
  auto integral = [](double a, double b) {  // midpoint rule in theta, x = (1 - cos theta) / 2
    const int n = 200000;
    const double ta = std::acos(1 - 2 * a), tb = std::acos(1 - 2 * b), h = (tb - ta) / n;
    double sum = 0;
    for (int i = 0; i < n; ++i) {
      const double t = ta + (i + 0.5) * h, x = 0.5 * (1 - std::cos(t));
      sum += std::sqrt((1 - x) / x) * 0.5 * std::sin(t) * h;
    }
    return sum;
  };
  const double share = integral(x_h, 1.0) / integral(0.0, 1.0);
  EXPECT_NEAR(share, 0.045, 0.001);
  EXPECT_NEAR(thin_airfoil_flap_load_share(x_h), share / (1 - x_h), 1e-4);
  // Full circle: thin-airfoil attached, an even plate at 90 deg, the flap leading in reverse.
  const AirfoilPolarParams pp = AirfoilPolarParams::from_model(hong_he().get(), "wing_aero.wing");
  const FlapLoadShareTable k(pp, x_h);
  EXPECT_NEAR(k(0.0), thin_airfoil_flap_load_share(x_h), 0.005);
  EXPECT_NEAR(k(M_PI / 2), 1.0, 1e-3);
  EXPECT_NEAR(k(-M_PI / 2), 1.0, 1e-3);
  EXPECT_GT(k(M_PI - 0.05), 1.5);
  EXPECT_NEAR(k(0.1), k(-0.1), 1e-9);
}

// Aircraft held with the body axes along the world's, rotors off, uniform wind at alpha to
// the wing chord; returns the wing_aero telemetry after the elevons settle at `deflection`.
std::array<double, 8> uniform_flow(bool section_load, double alpha, double deflection) {
  ModelPtr m = hong_he();
  set_param(m.get(), "propwash.enabled", {0});
  set_param(m.get(), "blade_element.enabled", {0});
  set_param(m.get(), "wing_aero.flap_section_load", {section_load ? 1.0 : 0.0});
  Simulation sim(std::move(m));
  const double p[3] = {0, 0, 3}, q[4] = {1, 0, 0, 0};
  hold_airframe(sim.mutable_model(), sim.data(), p, q);
  UniformWind wind({-10 * std::sin(alpha), 0, 10 * std::cos(alpha)});
  sim.set_wind(&wind);
  for (int j = 0; j < sim.n_elevons(); ++j) sim.set_servo(j, deflection);
  for (int k = 0; k < 2000; ++k) sim.step();
  const double* t = wing_telemetry(sim);
  return {t[0], t[1], t[2], t[3], t[4], t[5], elevon_value(sim, 0, WingAeroTelemetry::kHingeMoment),
          elevon_value(sim, 1, WingAeroTelemetry::kHingeMoment)};
}

TEST(PhysicsWingAero, ElevonCarriesTheFlapShareOfTheSectionLoadAndTheSectionKeepsItsLift) {
  const double alpha = 4 * kDeg;
  const auto plate = uniform_flow(false, alpha, 0), section = uniform_flow(true, alpha, 0);
  // Same total lift (the wing strips ahead take over what the elevon no longer carries) ...
  EXPECT_NEAR(section[0], plate[0], 0.01 * std::fabs(plate[0]));
  // ... the elevon only the thin-airfoil share (its hinge moment is its own normal force
  // times the quarter-chord arm) ...
  const double k = thin_airfoil_flap_load_share(0.22 / 0.28);
  EXPECT_NEAR(section[6] / plate[6], k, 0.03);
  EXPECT_NEAR(section[7] / plate[7], k, 0.03);
  // ... so the centre of pressure moves forward: less nose-down moment (My = z F_x).
  const double z_plate = plate[4] / plate[0], z_section = section[4] / section[0];
  EXPECT_LT(z_section, z_plate - 0.005);
  // A deflected elevon's own load is unchanged: the section's flap lift stays (K_e).
  const double delta = 5 * kDeg;
  const auto plate_d = uniform_flow(false, 0, delta), section_d = uniform_flow(true, 0, delta);
  EXPECT_NEAR(section_d[0], plate_d[0], 0.01 * std::fabs(plate_d[0]));
  EXPECT_NEAR(section_d[6], plate_d[6], 0.02 * std::fabs(plate_d[6]));
  EXPECT_GT(std::fabs(plate_d[0]), 1.0);
}

TEST(PhysicsWingAero, StepDoesNotAllocate) {
  const double p_air[3] = {0, 0, 2.0};
  HeldAircraft a(p_air);
  auto fans = std::make_shared<FanWind>(std::vector<FanJet>{calibrated_fan_jet({-1.0, -0.3, 1.88}, {1, 0, 0})});
  CompositeWind wind({fans, std::make_shared<UniformWind>(std::array<double, 3>{0.5, 0, 0})});
  a.sim().set_wind(&wind);
  for (int i = 0; i < 2; ++i) a.sim().set_throttle(i, 0.55);
  a.run(0.05);
  test::CountAllocations count;
  a.run(0.02);
  count.stop();
  EXPECT_EQ(count.counts().total(), 0u);
}

// -------------------------------------------------------------------------------- fans

TEST(PhysicsFan, CalibratedJetGivesFourPointFiveMetresPerSecondAtOneMetreThenDecaysAndSpreads) {
  const FanJet jet = calibrated_fan_jet({0, 0, 1}, {2, 0, 0});  // direction normalised
  FanWind fan({jet});
  auto u = [&](double x, double r) {
    const double p[3] = {x, r, 1};
    double v[3];
    fan.velocity_W(p, 0.0, v);
    EXPECT_NEAR(v[1], 0.0, 1e-12);
    EXPECT_NEAR(v[2], 0.0, 1e-12);
    return v[0];
  };
  EXPECT_NEAR(u(1.0, 0), 4.5, 0.05 * 4.5);  // paper SIV-C
  EXPECT_GT(jet.exit_velocity_m_s, 4.5);
  // Decays along the axis beyond the core...
  EXPECT_LT(u(2.0, 0), 0.8 * u(1.0, 0));
  EXPECT_LT(u(3.0, 0), 0.85 * u(2.0, 0));
  // ... conserving momentum flux (u_c b = const), and spreads.
  for (double x : {1.5, 2.0, 3.0, 5.0}) {
    EXPECT_NEAR(u(x, 0) * fan_half_width(jet, x), u(1.0, 0) * fan_half_width(jet, 1.0), 1e-9);
    EXPECT_NEAR(u(x, fan_half_width(jet, x)), 0.5 * u(x, 0), 1e-9);  // half-velocity radius
  }
  EXPECT_GT(fan_half_width(jet, 3.0), fan_half_width(jet, 1.0));
  EXPECT_LT(u(1.0, 0.5), 0.1 * u(1.0, 0));  // 0.5 m off the axis at 1 m: little wind
  EXPECT_EQ(u(-0.1, 0), 0.0);               // nothing behind the fan
  // Switching: linear ramp of the exit velocity.
  FanJet timed = jet;
  timed.t_on_s = 1.0;
  timed.t_off_s = 5.0;
  timed.ramp_s = 2.0;
  EXPECT_EQ(fan_envelope(timed, 0.5), 0.0);
  EXPECT_NEAR(fan_envelope(timed, 2.0), 0.5, 1e-12);
  EXPECT_EQ(fan_envelope(timed, 4.0), 1.0);
  EXPECT_NEAR(fan_envelope(timed, 6.0), 0.5, 1e-12);
  EXPECT_EQ(fan_envelope(timed, 8.0), 0.0);
  EXPECT_THROW(FanWind({FanJet{{0, 0, 0}, {0, 0, 0}}}), std::runtime_error);
}

TEST(PhysicsFan, FanOnOneSideOfTheWingMakesAYawMoment) {
  // Hover pose at 2 m, rotors off; a fan 1 m away blowing along body +x (world +x) at one
  // half of the wing. Body y = world -y in this pose: body +y (rotor 1 side) is world -y.
  auto yaw_with_fan_at = [](double world_y) {
    ModelPtr m = hong_he();
    set_param(m.get(), "blade_element.enabled", {0});
    const double p[3] = {0, 0, 2.0};
    HeldAircraft a(p, std::move(m));
    FanWind fan({calibrated_fan_jet({-1.0, world_y, 2.0 - 0.12}, {1, 0, 0})});
    a.sim().set_wind(&fan);
    a.run(0.01);
    return std::make_pair(a.moment(2), a.force(0));
  };
  const auto plus_y = yaw_with_fan_at(-0.3);   // body +y half
  const auto minus_y = yaw_with_fan_at(0.3);   // body -y half
  const auto centre = yaw_with_fan_at(0.0);
  // Wind pushes the wing towards +x; on the +y half tau_z = -y F_x < 0.
  EXPECT_GT(plus_y.second, 0.5);
  EXPECT_LT(plus_y.first, -0.05);
  EXPECT_NEAR(minus_y.first, -plus_y.first, 1e-6);
  EXPECT_NEAR(centre.first, 0.0, 1e-6);
  // The order of magnitude: flat-plate drag of the immersed wing area times its arm.
  const double q = 0.5 * 1.225 * 4.5 * 4.5;
  EXPECT_LT(std::fabs(plus_y.first), q * 1.2 * 1.07 * 0.22 * 0.5);
}

}  // namespace
}  // namespace hongsim
