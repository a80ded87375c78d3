// Equivalence: the rotor on the test stand and rotor 1 on the aircraft are one propulsion
// unit, so for the same state relative to the rotor frame (hub angle and speed, hinge
// angles and rates, inflow state in d->userdata) one apply_effects() gives the same blade
// wrenches in the rotor frame - whatever the aircraft's pose. And rotor 2 is rotor 1's
// mirror image: the mirrored state gives the mirrored wrench.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "physics/blade_element_rotor.h"
#include "physics/rotor_geometry.h"
#include "sim/hold_weld.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/simulation.h"

namespace hongsim {
namespace {

// Rotor state in rotor-frame terms.
struct RotorState {
  double spin_angle, spin_rate;      // joint coordinates
  double hinge[2], hinge_rate[2];    // joint coordinates
  double v0, w_R[2];                 // inflow state: uniform, first harmonic (rotor frame)
};

// A state away from every symmetry: lagged and leading blades moving, a tilted inflow.
constexpr RotorState kState{0.7, 560.0, {0.10, -0.05}, {3.0, -2.0}, 5.2, {0.4, -0.3}};

// Wrench of one blade in the rotor frame, torque about the hub.
struct Wrench { std::array<double, 3> f, tau; };

int inflow_offset(const Simulation& sim) {
  for (const auto& slot : sim.layout().slots())
    if (slot.owner == "induced_inflow") return slot.offset;
  ADD_FAILURE() << "no induced_inflow slot";
  return 0;
}

void set_rotor_state(Simulation& sim, int rotor_index, const RotorState& s) {
  const RotorRef& r = sim.rotor_aero().rotors().at(rotor_index);
  mjData* d = sim.data();
  d->qpos[r.spin_qpos] = s.spin_angle;
  d->qvel[r.spin_dof] = s.spin_rate;
  for (int k = 0; k < 2; ++k) {
    d->qpos[r.blades[k].hinge_qpos] = s.hinge[k];
    d->qvel[r.blades[k].hinge_dof] = s.hinge_rate[k];
  }
  double* inflow = d->userdata + inflow_offset(sim) + 3 * rotor_index;
  inflow[0] = s.v0;
  inflow[1] = s.w_R[0];
  inflow[2] = s.w_R[1];
}

// One effects pass on the current state; returns both blades' wrenches in the rotor frame.
std::array<Wrench, 2> blade_wrenches(Simulation& sim, int rotor_index) {
  sim.step1();
  sim.apply_effects();
  const mjData* d = sim.data();
  const RotorRef& r = sim.rotor_aero().rotors().at(rotor_index);
  double R_WR[9], p_WR[3];
  rotor_frame_W(d, r, R_WR, p_WR);
  std::array<Wrench, 2> out{};
  for (int k = 0; k < 2; ++k) {
    const int b = r.blades[k].body;
    const double* xfrc = d->xfrc_applied + 6 * b;
    double arm[3], m[3], tau_W[3];
    mju_sub3(arm, d->xipos + 3 * b, p_WR);  // xfrc_applied acts at the body's centre of mass
    mju_cross(m, arm, xfrc);
    mju_add3(tau_W, xfrc + 3, m);
    mju_mulMatTVec(out[k].f.data(), R_WR, xfrc, 3, 3);
    mju_mulMatTVec(out[k].tau.data(), R_WR, tau_W, 3, 3);
  }
  return out;
}

double scale_of(const std::array<Wrench, 2>& w) {
  double s = 0;
  for (const auto& b : w)
    for (int i = 0; i < 3; ++i) s = std::max({s, std::fabs(b.f[i]), std::fabs(b.tau[i])});
  return s;
}

// Holds the aircraft so that rotor 1's frame is R_WR_target at p_WR_target.
void hold_rotor1_at(Simulation& sim, const double R_WR_target[9], const double p_WR_target[3]) {
  const RotorRef& r = sim.rotor_aero().rotors().at(0);
  const mjModel* m = sim.model();
  ASSERT_EQ(r.parent_body, require_id(m, mjOBJ_BODY, "airframe"));
  // R_WB = R_WR R_BR^T, p_WB = p_WR - R_WB p_BR.
  double R_WB[9], q_WB[4], p_WB[3], rotated[3];
  mju_mulMatMatT(R_WB, R_WR_target, r.R_PR, 3, 3, 3);
  mju_mat2Quat(q_WB, R_WB);
  mju_rotVecMat(rotated, r.p_PR, R_WB);
  mju_sub3(p_WB, p_WR_target, rotated);
  hold_airframe(sim.mutable_model(), sim.data(), p_WB, q_WB);
}

// Tolerance: the two models reach the blade frames through different kinematic chains
// (world-mount-hub-blade vs world-airframe-hub-blade), so frames differ by a few ulps
// (~1e-16 relative); the element loop amplifies that by at most the conditioning of
// atan2/sqrt near the root (~1e3). 1e-9 of the largest wrench component leaves six orders
// of margin and still fails on any modelling difference (a 1e-6 rad pitch error alone
// changes the blade force by ~1e-5 of itself).
constexpr double kRelTol = 1e-9;

void expect_same(const std::array<Wrench, 2>& a, const std::array<Wrench, 2>& b,
                 const std::string& what) {
  const double tol = kRelTol * scale_of(a);
  ASSERT_GT(scale_of(a), 0.1) << what << ": no aerodynamic load at all";
  for (int k = 0; k < 2; ++k)
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(a[k].f[i], b[k].f[i], tol) << what << " blade " << k + 1 << " force " << i;
      EXPECT_NEAR(a[k].tau[i], b[k].tau[i], tol) << what << " blade " << k + 1 << " torque " << i;
    }
}

void expect_same_telemetry(const Simulation& a, int ra, const Simulation& b, int rb, double tol) {
  const double* ta = a.rotor_aero().telemetry(a.data(), ra);
  const double* tb = b.rotor_aero().telemetry(b.data(), rb);
  for (int i : {RotorAeroTelemetry::kThrust, RotorAeroTelemetry::kMoment1,
                RotorAeroTelemetry::kMoment1 + 1, RotorAeroTelemetry::kShaftTorque,
                RotorAeroTelemetry::kInflowV0, RotorAeroTelemetry::kGroundFactor})
    EXPECT_NEAR(ta[i], tb[i], tol * std::max(1.0, std::fabs(ta[i]))) << "telemetry " << i;
}

TEST(RotorEquivalence, StandAndAircraftRotor1GiveTheSameWrenchUpright) {
  // The aircraft held so that rotor 1's frame coincides with the stand rotor's, at the same
  // height (the rotor ground effect sees the same hub height).
  Simulation stand(load_model(bundled_model("test_stand.xml")), "stand");
  Simulation aircraft(load_model(bundled_model("hong_he.xml")), "aircraft");
  mj_kinematics(stand.model(), stand.data());
  double R_WR[9], p_WR[3];
  rotor_frame_W(stand.data(), stand.rotor_aero().rotors()[0], R_WR, p_WR);
  hold_rotor1_at(aircraft, R_WR, p_WR);

  set_rotor_state(stand, 0, kState);
  set_rotor_state(aircraft, 0, kState);
  const auto w_stand = blade_wrenches(stand, 0);
  const auto w_aircraft = blade_wrenches(aircraft, 0);
  // The placement worked: same rotor frame in the world.
  double R2[9], p2[3];
  rotor_frame_W(aircraft.data(), aircraft.rotor_aero().rotors()[0], R2, p2);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(R2[i], R_WR[i], 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p2[i], p_WR[i], 1e-12);

  expect_same(w_stand, w_aircraft, "upright");
  expect_same_telemetry(stand, 0, aircraft, 0, kRelTol);
}

TEST(RotorEquivalence, StandAndAircraftRotor1AgreeInTheRotorFrameAtAnyPose) {
  // The aircraft tilted and turned arbitrarily, far from the stand: compared in the rotor
  // frame. Ground effect off in both (it depends on the hub's height and tilt, not on the
  // rotor-frame state).
  ModelPtr ms = load_model(bundled_model("test_stand.xml"));
  ModelPtr ma = load_model(bundled_model("hong_he.xml"));
  set_param(ms.get(), "rotor_ground_effect.enabled", {0});
  set_param(ma.get(), "rotor_ground_effect.enabled", {0});
  Simulation stand(std::move(ms), "stand");
  Simulation aircraft(std::move(ma), "aircraft");
  double q[4] = {0.8, 0.3, -0.4, 0.33}, R_WR[9];
  mju_normalize4(q);
  mju_quat2Mat(R_WR, q);
  const double p_WR[3] = {4.0, -2.5, 7.0};
  hold_rotor1_at(aircraft, R_WR, p_WR);

  set_rotor_state(stand, 0, kState);
  set_rotor_state(aircraft, 0, kState);
  const auto w_stand = blade_wrenches(stand, 0);
  const auto w_aircraft = blade_wrenches(aircraft, 0);
  expect_same(w_stand, w_aircraft, "tilted");
  expect_same_telemetry(stand, 0, aircraft, 0, kRelTol);
}

TEST(RotorEquivalence, Rotor2IsTheMirrorImageOfRotor1) {
  // hong_he.xml: rotor 2 = rotor 1 reflected through the body x-z plane (rotor-frame y ->
  // -y), spin axis reversed. The reflection maps rotor 1's joint state (q, beta_k) to rotor
  // 2's (q, -beta_k) - same spin coordinate, mirrored hinge angles - and the inflow gradient
  // (w_x, w_y) to (w_x, -w_y). Forces (polar vectors) map by M = diag(1, -1, 1), torques
  // (axial vectors) by -M: (-tau_x, tau_y, -tau_z).
  Simulation aircraft(load_model(bundled_model("hong_he.xml")), "aircraft");
  const double p_WB[3] = {0, 0, 1.5}, q_WB[4] = {0, 1, 0, 0};  // upright: both hubs at one height
  hold_airframe(aircraft.mutable_model(), aircraft.data(), p_WB, q_WB);
  RotorState mirrored = kState;
  for (int k = 0; k < 2; ++k) {
    mirrored.hinge[k] = -kState.hinge[k];
    mirrored.hinge_rate[k] = -kState.hinge_rate[k];
  }
  mirrored.w_R[1] = -kState.w_R[1];
  set_rotor_state(aircraft, 0, kState);
  set_rotor_state(aircraft, 1, mirrored);
  aircraft.step1();
  aircraft.apply_effects();
  // Read both rotors from the same effects pass.
  const mjData* d = aircraft.data();
  std::array<std::array<Wrench, 2>, 2> w{};
  for (int ir = 0; ir < 2; ++ir) {
    const RotorRef& r = aircraft.rotor_aero().rotors()[ir];
    double R_WR[9], p_WR[3];
    rotor_frame_W(d, r, R_WR, p_WR);
    for (int k = 0; k < 2; ++k) {
      const int b = r.blades[k].body;
      const double* xfrc = d->xfrc_applied + 6 * b;
      double arm[3], m[3], tau_W[3];
      mju_sub3(arm, d->xipos + 3 * b, p_WR);
      mju_cross(m, arm, xfrc);
      mju_add3(tau_W, xfrc + 3, m);
      mju_mulMatTVec(w[ir][k].f.data(), R_WR, xfrc, 3, 3);
      mju_mulMatTVec(w[ir][k].tau.data(), R_WR, tau_W, 3, 3);
    }
  }
  std::array<Wrench, 2> expected{};
  for (int k = 0; k < 2; ++k) {
    expected[k].f = {w[0][k].f[0], -w[0][k].f[1], w[0][k].f[2]};
    expected[k].tau = {-w[0][k].tau[0], w[0][k].tau[1], -w[0][k].tau[2]};
  }
  expect_same(expected, w[1], "mirror");
  const double* t1 = aircraft.rotor_aero().telemetry(d, 0);
  const double* t2 = aircraft.rotor_aero().telemetry(d, 1);
  const double tol = kRelTol * std::fabs(t1[RotorAeroTelemetry::kThrust]);
  EXPECT_NEAR(t2[RotorAeroTelemetry::kThrust], t1[RotorAeroTelemetry::kThrust], tol);
  EXPECT_NEAR(t2[RotorAeroTelemetry::kMoment1], t1[RotorAeroTelemetry::kMoment1], tol);
  EXPECT_NEAR(t2[RotorAeroTelemetry::kMoment1 + 1], -t1[RotorAeroTelemetry::kMoment1 + 1], tol);
  EXPECT_NEAR(t2[RotorAeroTelemetry::kShaftTorque], -t1[RotorAeroTelemetry::kShaftTorque], tol);
}

}  // namespace
}  // namespace hongsim
