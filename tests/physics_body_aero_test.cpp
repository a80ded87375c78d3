// body_aero: the pod and the landing gear by the cross-flow principle. Segment forces against
// the closed forms (Allen & Perkins cross flow, slender-body normal force, sphere drag), the
// geometry read from the geoms, the signs of the moments on the aircraft, the switch.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "physics/body_aero.h"
#include "sim/environment.h"
#include "sim/hold_weld.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/simulation.h"
#include "support/alloc_counter.h"
#include "support/temp_mjcf.h"

namespace hongsim {
namespace {

constexpr double kRho = 1.225;
constexpr double kTailDown[4] = {0, 1, 0, 0};  // body z = world -z, body x = world x
constexpr double kIdentity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

ModelPtr hong_he() { return load_model(bundled_model("hong_he.xml")); }

const double* body_telemetry(const Simulation& sim) {
  for (const auto& s : sim.layout().slots())
    if (s.owner == "body_aero.telemetry") return sim.data()->userdata + s.offset;
  throw std::runtime_error("no body_aero telemetry");
}

TEST(BodyAero, GeometryComesFromTheGeoms) {
  ModelPtr m = hong_he();
  StateLayout layout;
  const BodyAero aero(m.get(), layout, nullptr);
  double nose = 1e9, end = -1e9, pod_length = 0;
  int feet = 0, strut_segments = 0;
  double strut_length = 0;
  for (const CrossFlowSegment& s : aero.segments()) {
    if (s.sphere) {
      ++feet;
      EXPECT_NEAR(s.half_width[0], 0.012, 1e-9);
      continue;
    }
    if (s.round) {
      ++strut_segments;
      strut_length += s.length_m;
      EXPECT_LE(s.length_m, 0.05 + 1e-12);
      continue;
    }
    EXPECT_NEAR(s.axis_B[2], 1.0, 1e-12);  // nose -> tail = body +z
    nose = std::min(nose, s.p_B[2] - 0.5 * s.length_m);
    end = std::max(end, s.p_B[2] + 0.5 * s.length_m);
    pod_length += s.length_m;
  }
  EXPECT_EQ(feet, 4);
  EXPECT_NEAR(nose, -0.271, 1e-9);        // LiDAR front face
  EXPECT_NEAR(end, 0.01, 1e-9);           // main-wing leading edge
  EXPECT_NEAR(pod_length, 0.281, 1e-9);   // contiguous
  EXPECT_NEAR(strut_length, 4 * std::hypot(0.12, 0.138), 1e-9);
  EXPECT_GT(strut_segments, 4);
}

// Pure cross flow: the viscous cross-flow drag of every pod segment, nothing else (u_a = 0).
TEST(BodyAero, BroadsideFlowGivesTheCrossFlowDrag) {
  ModelPtr m = hong_he();
  StateLayout layout;
  const BodyAero aero(m.get(), layout, nullptr);
  const double u[3] = {-6.0, 0, 0};  // air moving towards body -x
  double sum = 0, expected = 0;
  for (const CrossFlowSegment& s : aero.segments()) {
    if (s.round || s.sphere) continue;
    double f[3], f0[3];
    aero.segment_force(s, kIdentity, u, f, f0);
    EXPECT_NEAR(f[1], 0, 1e-12);
    EXPECT_NEAR(f[2], 0, 1e-12);
    EXPECT_NEAR(f0[0] * f0[0] + f0[1] * f0[1] + f0[2] * f0[2], 0, 1e-24);
    sum += f[0];
    expected += -0.5 * kRho * 0.95 * 2 * s.half_width[1] * s.length_m * 36.0;  // width along y
  }
  EXPECT_NEAR(sum, expected, 1e-12);
  // LiDAR 61.2 mm x 91 mm + pod 70 mm x 190 mm.
  EXPECT_NEAR(sum, -0.5 * kRho * 0.95 * 36.0 * (0.0612 * 0.091 + 0.070 * 0.190), 1e-9);
}

// Small angle: the slender-body normal force is rho u_a u_n cos(a/2) m'/rho of the largest
// section (the sum of the growths), at the nose and the step; plus the nose face's drag.
TEST(BodyAero, SlenderBodyNormalForceAtTheNose) {
  ModelPtr m = hong_he();
  StateLayout layout;
  const BodyAero aero(m.get(), layout, nullptr);
  const double alpha = 10 * M_PI / 180, V = 9.0;
  const double u[3] = {-V * std::sin(alpha), 0, V * std::cos(alpha)};  // from the nose, cross flow -x
  double n_start = 0, axial = 0;
  for (const CrossFlowSegment& s : aero.segments()) {
    if (s.round || s.sphere) continue;
    double f[3], f0[3];
    aero.segment_force(s, kIdentity, u, f, f0);
    n_start += f0[0];
    axial += f0[2];
  }
  const double a_pod = 0.035;  // the fuselage's half width across an x cross flow
  const double expected =
      -kRho * u[2] * (-u[0]) * std::cos(0.5 * alpha) * 1.51 * M_PI * a_pod * a_pod;
  EXPECT_NEAR(n_start, expected, 1e-12);
  EXPECT_NEAR(axial, 0.5 * kRho * 0.8 * (0.0648 * 0.0612) * u[2] * u[2], 1e-12);
}

TEST(BodyAero, FeetTakeSphereDrag) {
  ModelPtr m = hong_he();
  StateLayout layout;
  const BodyAero aero(m.get(), layout, nullptr);
  const double u[3] = {3, -4, 0};
  for (const CrossFlowSegment& s : aero.segments()) {
    if (!s.sphere) continue;
    double f[3], f0[3];
    aero.segment_force(s, kIdentity, u, f, f0);
    const double k = 0.5 * kRho * 0.47 * M_PI * 0.012 * 0.012 * 5.0;
    EXPECT_NEAR(f[0], 3 * k, 1e-15);
    EXPECT_NEAR(f[1], -4 * k, 1e-15);
  }
}

// The aircraft in the transition's flow (body frame: 9.6 m/s from the nose at 25 deg, air
// moving towards -x): the pod ahead of the centre of mass pitches the nose up, away from the
// flow (destabilising: towards a larger angle of attack), the gear behind it down
// (stabilising). Rotors and wing off: body_aero alone.
double transition_flow_pitch_moment(bool pod, bool gear) {
  ModelPtr m = hong_he();
  for (const char* name : {"wing_aero.enabled", "blade_element.enabled"}) set_param(m.get(), name, {0});
  if (!pod)
    for (const char* name : {"body_aero.pod.cd_crossflow", "body_aero.pod.added_mass", "body_aero.pod.cd_nose"})
      set_param(m.get(), name, {0});
  if (!gear)
    for (const char* name : {"body_aero.gear.cd_crossflow", "body_aero.gear.cd_sphere"}) set_param(m.get(), name, {0});
  Simulation sim(std::move(m));
  const double p[3] = {0, 0, 3};
  hold_airframe(sim.mutable_model(), sim.data(), p, kTailDown);
  const double a = 25 * M_PI / 180, V = 9.6;
  UniformWind wind({-V * std::sin(a), 0, -V * std::cos(a)});  // world = body with y, z flipped
  sim.set_wind(&wind);
  for (int k = 0; k < 20; ++k) sim.step();
  return body_telemetry(sim)[BodyAeroTelemetry::kMoment + 1];
}

TEST(BodyAero, PodDestabilisesGearStabilises) {
  const double pod = transition_flow_pitch_moment(true, false);
  const double gear = transition_flow_pitch_moment(false, true);
  const double both = transition_flow_pitch_moment(true, true);
  std::printf("pitch moment at 9.6 m/s, 25 deg: pod %+.4f, gear %+.4f, both %+.4f N m\n", pod, gear, both);
  EXPECT_GT(pod, 0.0);   // +tau_y: nose up, to a larger angle of attack
  EXPECT_LT(gear, 0.0);
  EXPECT_NEAR(both, pod + gear, 1e-5);  // the weld lets the aircraft creep
}

// Off: nothing applied, no telemetry; a geom list naming a wrong kind of geom is an error.
TEST(BodyAero, SwitchAndBadGeomLists) {
  ModelPtr m = hong_he();
  for (const char* name : {"wing_aero.enabled", "blade_element.enabled", "ground_pitch_disturbance.enabled",
                           "body_aero.enabled"})
    set_param(m.get(), name, {0});
  Simulation sim(std::move(m));
  const double p[3] = {0, 0, 3};
  hold_airframe(sim.mutable_model(), sim.data(), p, kTailDown);
  UniformWind wind({-4, 0, -9});
  sim.set_wind(&wind);
  for (int k = 0; k < 20; ++k) sim.step();
  const int airframe = mj_name2id(sim.model(), mjOBJ_BODY, "airframe");
  for (int i = 0; i < 6; ++i) EXPECT_EQ(sim.data()->xfrc_applied[6 * airframe + i], 0.0);
  for (int i = 0; i < BodyAeroTelemetry::kSize; ++i) EXPECT_EQ(body_telemetry(sim)[i], 0.0);

  test::TempMjcfDir dir("body_aero_geoms");
  dir.replace("airframe_aero.xml", "data=\"lidar fuselage\"", "data=\"lidar gear1\"");
  try {
    Simulation bad(load_model(dir.path("hong_he.xml")));
    FAIL() << "a sphere in the pod list was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gear1"), std::string::npos) << e.what();
  }
}

// An unknown <custom><text> is rejected by name, as an unknown numeric is.
TEST(BodyAero, UnknownTextParameterIsRejected) {
  test::TempMjcfDir dir("body_aero_text");
  dir.replace("airframe_aero.xml", "<text name=\"body_aero.gear.geoms\"", "<text name=\"body_aero.gear.geomz\"");
  try {
    load_model(dir.path("hong_he.xml"));
    FAIL() << "an unknown text parameter was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("body_aero.gear.geomz"), std::string::npos) << e.what();
  }
}

// In flight the effect allocates nothing.
TEST(BodyAero, StepDoesNotAllocate) {
  Simulation sim(hong_he());
  const double p[3] = {0, 0, 3};
  hold_airframe(sim.mutable_model(), sim.data(), p, kTailDown);
  UniformWind wind({-4, 0, -9});
  sim.set_wind(&wind);
  for (int k = 0; k < 20; ++k) sim.step();
  HONGSIM_REQUIRE_ALLOC_COUNTER();
  test::CountAllocations count;
  for (int k = 0; k < 100; ++k) sim.step();
  count.stop();
  EXPECT_EQ(count.counts().total(), 0u);
}

}  // namespace
}  // namespace hongsim
