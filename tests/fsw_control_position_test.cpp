// Position controller (PX4 PositionControl) on a point mass with ideal thrust-vector
// control: the force is the controller's thrust f [N] along -z_B of the desired attitude.
// Controller at 50 Hz (DESIGN §3: position 50-100 Hz), plant at 1 kHz, NED, 2.25 kg.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "fsw/control/attitude_control.h"
#include "fsw/control/control_params.h"
#include "fsw/control/position_control.h"
#include "fsw/control/rate_control.h"
#include "fsw/frames.h"
#include "support/alloc_counter.h"

namespace hongsim::control {
namespace {

using Eigen::Vector3d;

constexpr double kDt = 1e-3;
constexpr int kPosDecimation = 20;  // 50 Hz
constexpr double kMass = 2.25;
constexpr double kDeg = M_PI / 180.0;

struct PointMass {
  double mass = kMass;
  Vector3d p = Vector3d::Zero(), v = Vector3d::Zero(), a = Vector3d::Zero();
  void step(const Vector3d& force_N, double dt) {
    a = force_N / mass + Vector3d(0, 0, kOneG);
    v += a * dt;
    p += v * dt;
  }
};

// Thrust force in N of an attitude setpoint: f along -z_B.
Vector3d thrust_force(const AttitudeSetpoint& sp) { return -sp.thrust_N * sp.q_NB_d.toRotationMatrix().col(2); }

struct Sim {
  PositionControl pc;
  PointMass body;
  Vector3d dist_N = Vector3d::Zero();  // constant disturbance force
  double max_tilt = 0.0, max_thrust_norm = 0.0;
  int k = 0;
  explicit Sim(const PositionControlParams& p, double controller_mass = kMass) : pc(p, controller_mass) {}
  template <class SetpointFn>
  void run(double duration, SetpointFn setpoint) {
    for (const int end = k + static_cast<int>(std::lround(duration / kDt)); k < end; ++k) {
      if (k % kPosDecimation == 0) {
        PositionState s;
        s.p_N = body.p;
        s.v_N = body.v;
        s.a_N = body.a;
        s.yaw = frames::euler_rpy(pc.attitude_setpoint().q_NB_d)(2);
        pc.set_state(s);
        pc.set_setpoint(setpoint(k * kDt));
        EXPECT_TRUE(pc.update(kPosDecimation * kDt));
        const AttitudeSetpoint& sp = pc.attitude_setpoint();
        max_tilt = std::max(max_tilt, std::acos(std::clamp(sp.q_NB_d.toRotationMatrix()(2, 2), -1.0, 1.0)));
        max_thrust_norm = std::max(max_thrust_norm, sp.thrust_norm);
      }
      body.step(thrust_force(pc.attitude_setpoint()) + dist_N, kDt);
    }
  }
};

TrajectorySetpoint hold(const Vector3d& p, double yaw = 0.0) {
  TrajectorySetpoint sp;
  sp.p_N = p;
  sp.yaw = yaw;
  return sp;
}

TEST(FswControlPosition, HoverThrustMappingInNewtons) {
  const PositionControlParams p = default_params().position;
  PositionControl pc(p, kMass);
  pc.set_state(PositionState{});
  pc.set_setpoint(hold(Vector3d::Zero()));
  ASSERT_TRUE(pc.update(0.02));
  // At rest on the setpoint: normalised thrust = MPC_THR_HOVER straight up, f = m g.
  EXPECT_NEAR(pc.thrust_setpoint()(2), -p.MPC_THR_HOVER, 1e-12);
  EXPECT_NEAR(pc.thrust_N(), kMass * kOneG, 1e-9);
  EXPECT_NEAR(pc.attitude_setpoint().thrust_N, kMass * kOneG, 1e-9);
  // Pure acceleration feed-forward of g tan(20 deg) north (below MPC_ACC_HOR_MAX): thrust
  // tilted 20 deg forward, f = m g / cos(20 deg).
  TrajectorySetpoint sp;
  sp.a_N = Vector3d(kOneG * std::tan(20 * kDeg), 0, 0);
  pc.reset();
  pc.set_setpoint(sp);
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_NEAR(pc.thrust_N(), kMass * kOneG / std::cos(20 * kDeg), 1e-9);
  EXPECT_NEAR(frames::euler_rpy(pc.attitude_setpoint().q_NB_d)(1), -20 * kDeg, 1e-9);  // nose down
  // Beyond MPC_ACC_HOR_MAX the horizontal demand is limited.
  sp.a_N = Vector3d(0, 2.0 * p.MPC_ACC_HOR_MAX, 0);
  pc.reset();
  pc.set_setpoint(sp);
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_NEAR(pc.acceleration_setpoint()(1), p.MPC_ACC_HOR_MAX, 1e-12);
  EXPECT_NEAR(frames::euler_rpy(pc.attitude_setpoint().q_NB_d)(0), std::atan(p.MPC_ACC_HOR_MAX / kOneG), 1e-9);
}

TEST(FswControlPosition, OneMetreStepsReachSetpointWithoutSteadyStateError) {
  const PositionControlParams p = default_params().position;
  const char* names[3] = {"north", "east", "down"};
  for (int axis = 0; axis < 3; ++axis) {
    Sim sim(p);
    Vector3d target = Vector3d::Zero();
    target(axis) = 1.0;
    double t90 = NAN, peak = 0.0, t_settle = 0.0;
    for (int i = 0; i < 2500; ++i) {  // 25 s in 10 ms slices
      sim.run(0.01, [&](double) { return hold(target); });
      const double y = sim.body.p(axis), t = sim.k * kDt;
      if (std::isnan(t90) && y >= 0.9) t90 = t;
      peak = std::max(peak, y);
      if (std::abs(y - 1.0) > 0.02) t_settle = t;
    }
    const double err = (sim.body.p - target).norm();
    std::printf("[measured] position 1 m %-5s step: t90 = %.2f s, overshoot = %.1f %%, 2 cm settling %.2f s, "
                "error after 25 s = %.2e m\n",
                names[axis], t90, 100.0 * (peak - 1.0), t_settle, err);
    EXPECT_LT(err, 1e-3) << names[axis];
    EXPECT_LT(peak - 1.0, 0.15) << names[axis];
    EXPECT_LT(t_settle, 6.0) << names[axis];
  }
}

TEST(FswControlPosition, IntegratorRemovesMassErrorAndSteadyWind) {
  // The vehicle is 10 % heavier than the controller believes and a constant 1 N pushes east:
  // only the velocity integrators can hold the setpoint.
  const PositionControlParams p = default_params().position;
  Sim sim(p, kMass);
  sim.body.mass = 1.1 * kMass;
  sim.dist_N = Vector3d(0.0, 1.0, 0.0);
  const Vector3d target(1.0, -0.5, -1.0);
  sim.run(25.0, [&](double) { return hold(target); });
  const double err = (sim.body.p - target).norm();
  std::printf("[measured] position with +10 %% mass and 1 N side force: error after 25 s = %.2e m, "
              "thrust = %.2f N (weight %.2f N)\n",
              err, sim.pc.thrust_N(), 1.1 * kMass * kOneG);
  EXPECT_LT(err, 2e-3);
  EXPECT_NEAR(sim.pc.thrust_N(), std::hypot(1.1 * kMass * kOneG, 1.0), 0.02);
  // Without integrators the error stays.
  PositionControlParams no_i = p;
  no_i.MPC_XY_VEL_I_ACC = no_i.MPC_Z_VEL_I_ACC = 0.0;
  Sim sim2(no_i, kMass);
  sim2.body.mass = 1.1 * kMass;
  sim2.dist_N = sim.dist_N;
  sim2.run(25.0, [&](double) { return hold(target); });
  EXPECT_GT((sim2.body.p - target).norm(), 0.1);
}

TEST(FswControlPosition, RespectsTiltLimitAndHoldsAltitudeOnLargeStep) {
  PositionControlParams p = default_params().position;
  p.MPC_TILTMAX_AIR = 20.0;
  p.MPC_ACC_HOR_MAX = 0.0;  // only the tilt limit bounds the horizontal demand
  Sim sim(p);
  double max_alt_err = 0.0, err_15 = 0.0;
  for (int i = 0; i < 3000; ++i) {
    if (i == 1500) err_15 = (sim.body.p - Vector3d(20.0, 10.0, 0.0)).norm();
    sim.run(0.01, [&](double) { return hold(Vector3d(20.0, 10.0, 0.0)); });
    max_alt_err = std::max(max_alt_err, std::abs(sim.body.p.z()));
  }
  const double err_30 = (sim.body.p - Vector3d(20.0, 10.0, 0.0)).norm();
  std::printf("[measured] 22 m step with MPC_TILTMAX_AIR 20 deg: max tilt %.3f deg, max altitude error %.1f mm, "
              "error %.1f cm after 15 s, %.2f cm after 30 s (integrator wound in the tilt-limited braking)\n",
              sim.max_tilt / kDeg, 1e3 * max_alt_err, 100 * err_15, 100 * err_30);
  EXPECT_LE(sim.max_tilt, 20.0 * kDeg + 1e-9);
  EXPECT_GT(sim.max_tilt, 19.0 * kDeg);  // the limit was reached
  EXPECT_LT(max_alt_err, 0.05);
  EXPECT_LE(sim.max_thrust_norm, p.MPC_THR_MAX + 1e-12);
  EXPECT_LT(err_30, 0.01);
  // The horizontal velocity setpoint respects MPC_XY_VEL_MAX.
  PositionControl pc(p, kMass);
  pc.set_state(PositionState{});
  pc.set_setpoint(hold(Vector3d(100, 0, -100)));
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_NEAR(pc.velocity_setpoint().head<2>().norm(), p.MPC_XY_VEL_MAX, 1e-12);
  EXPECT_NEAR(pc.velocity_setpoint()(2), -p.MPC_Z_VEL_MAX_UP, 1e-12);
}

TEST(FswControlPosition, TracksCircleWithFeedForward) {
  // 1 m radius circle, 5 s period, with position, velocity and acceleration from the
  // trajectory: feed-forward makes the tracking error small.
  PositionControlParams p = default_params().position;
  const double w = 2 * M_PI / 5.0, r = 1.0;
  auto circle = [&](double t, bool ff) {
    TrajectorySetpoint sp;
    sp.p_N = Vector3d(r * std::cos(w * t), r * std::sin(w * t), -1.0);
    if (ff) {
      sp.v_N = Vector3d(-r * w * std::sin(w * t), r * w * std::cos(w * t), 0.0);
      sp.a_N = Vector3d(-r * w * w * std::cos(w * t), -r * w * w * std::sin(w * t), 0.0);
    }
    sp.yaw = 0.0;
    return sp;
  };
  // Modes: 0 no feed-forward; 1 feed-forward with PX4's D on the measured acceleration;
  // 2 feed-forward with HS_VEL_D_FF = 1 (D on the acceleration error).
  double worst[3] = {0, 0, 0};
  for (int mode = 0; mode < 3; ++mode) {
    const bool ff = mode > 0;
    p.HS_VEL_D_FF = mode == 2 ? 1 : 0;
    Sim sim(p);
    sim.body.p = Vector3d(r, 0, -1.0);
    sim.body.v = Vector3d(0, r * w, 0);
    sim.run(5.0, [&](double t) { return circle(t, ff); });
    for (int i = 0; i < 500; ++i) {
      sim.run(0.01, [&](double t) { return circle(t, ff); });
      // Compare against the setpoint at the plant's time.
      worst[mode] = std::max(worst[mode], (sim.body.p - circle(sim.k * kDt, true).p_N).norm());
    }
  }
  const double a_c = r * w * w, kd = p.MPC_XY_VEL_D_ACC, kvkp = p.MPC_XY_VEL_P_ACC * p.MPC_XY_P;
  std::printf("[measured] 1 m circle, 5 s period (a = %.2f m/s^2): max error %.1f cm without feed-forward, "
              "%.1f cm with (PX4 D on measured acceleration; predicted D a / (Kv Kp) = %.1f cm), "
              "%.2f cm with HS_VEL_D_FF = 1\n",
              a_c, 100 * worst[0], 100 * worst[1], 100 * kd * a_c / kvkp, 100 * worst[2]);
  EXPECT_LT(worst[1], 0.25 * worst[0]);
  EXPECT_NEAR(worst[1], kd * a_c / kvkp, 0.3 * kd * a_c / kvkp);  // PX4's known D-vs-feed-forward lag
  EXPECT_LT(worst[2], 0.01);
}

TEST(FswControlPosition, YawAlongHorizontalVelocity) {
  PositionControlParams p = default_params().position;
  p.MPC_YAW_MODE = 3;
  PositionControl pc(p, kMass);
  PositionState s;
  s.yaw = 0.4;
  pc.set_state(s);
  auto vel_sp = [](double vn, double ve) {
    TrajectorySetpoint sp;
    sp.p_N = Vector3d::Zero();
    sp.v_N = Vector3d(vn, ve, 0.0);
    return sp;
  };
  // Below the speed threshold at the start: hold the current yaw.
  pc.set_setpoint(vel_sp(0.05, 0.0));
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_DOUBLE_EQ(pc.yaw_setpoint(), 0.4);
  pc.set_setpoint(vel_sp(1.0, 1.0));
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_NEAR(pc.yaw_setpoint(), M_PI / 4, 1e-12);
  pc.set_setpoint(vel_sp(0.0, -2.0));
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_NEAR(pc.yaw_setpoint(), -M_PI / 2, 1e-12);
  EXPECT_NEAR(frames::euler_rpy(pc.attitude_setpoint().q_NB_d)(2), -M_PI / 2, 1e-9);
  pc.set_setpoint(vel_sp(-1.0, -1e-9));
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_NEAR(std::abs(pc.yaw_setpoint()), M_PI, 1e-6);  // flying south
  // Slow again: hold the last heading.
  pc.set_setpoint(vel_sp(0.1, 0.1));
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_NEAR(std::abs(pc.yaw_setpoint()), M_PI, 1e-6);
  // No velocity feed-forward: the controller's own velocity setpoint (towards a position
  // 5 m east) sets the heading.
  TrajectorySetpoint east;
  east.p_N = Vector3d(0.0, 5.0, 0.0);
  pc.set_state(PositionState{});
  pc.set_setpoint(east);
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_NEAR(pc.yaw_setpoint(), M_PI / 2, 1e-12);
  // Mode 0 takes the setpoint's yaw, NaN = current yaw.
  p.MPC_YAW_MODE = 0;
  pc.set_params(p);
  east.yaw = 1.0;
  pc.set_setpoint(east);
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_EQ(pc.yaw_setpoint(), 1.0);
  east.yaw = NAN;
  s.yaw = -0.7;
  pc.set_state(s);
  pc.set_setpoint(east);
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_EQ(pc.yaw_setpoint(), -0.7);
}

TEST(FswControlPosition, YawAlongEstimatedVelocity) {
  // HS_YAW_VEL_SRC 1: the heading of the vehicle's own velocity, not the trajectory's, while
  // the trajectory's yawspeed stays the feed-forward; slow flight holds the last heading.
  PositionControlParams p = default_params().position;
  p.MPC_YAW_MODE = 3;
  p.HS_YAW_VEL_SRC = 1;
  PositionControl pc(p, kMass);
  TrajectorySetpoint sp;
  sp.p_N = Vector3d::Zero();
  sp.v_N = Vector3d(1.0, 0.0, 0.0);  // the trajectory heads north ...
  sp.yawspeed = 0.3;
  PositionState s;
  s.v_N = Vector3d(0.0, 0.8, 0.0);   // ... the vehicle is flying east
  pc.set_state(s);
  pc.set_setpoint(sp);
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_NEAR(pc.yaw_setpoint(), M_PI / 2, 1e-12);
  EXPECT_EQ(pc.yawspeed_setpoint(), 0.3);
  s.v_N = Vector3d(0.1, -0.1, 0.0);  // below HS_YAW_VEL_MIN
  pc.set_state(s);
  ASSERT_TRUE(pc.update(0.02));
  EXPECT_NEAR(pc.yaw_setpoint(), M_PI / 2, 1e-12);
  p.HS_YAW_VEL_SRC = 2;
  EXPECT_THROW(pc.set_params(p), std::invalid_argument);
}

TEST(FswControlPosition, VelocityModeAndInvalidSetpoints) {
  const PositionControlParams p = default_params().position;
  Sim sim(p);
  TrajectorySetpoint vel;
  vel.v_N = Vector3d(1.0, -0.5, -0.3);  // no position: velocity control
  sim.run(20.0, [&](double) { return vel; });
  EXPECT_LT((sim.body.v - vel.v_N).norm(), 2e-3);

  PositionControl pc(p, kMass);
  pc.set_state(PositionState{});
  TrajectorySetpoint bad;
  bad.p_N = Vector3d(1.0, NAN, 0.0);  // x without y
  pc.set_setpoint(bad);
  EXPECT_FALSE(pc.update(0.02));
  pc.set_setpoint(TrajectorySetpoint{});  // nothing set
  EXPECT_FALSE(pc.update(0.02));
  EXPECT_THROW(PositionControl(p, 0.0), std::invalid_argument);
  PositionControlParams q = p;
  q.MPC_THR_HOVER = 0.05;  // below MPC_THR_MIN
  EXPECT_THROW(PositionControl(q, kMass), std::invalid_argument);
}

TEST(FswControlPosition, CascadeUpdatesDoNotAllocate) {
  HONGSIM_REQUIRE_ALLOC_COUNTER();
  ControlParams cp = default_params();
  cp.position.MPC_YAW_MODE = 3;
  PositionControl pc(cp.position, kMass);
  AttitudeControl att(cp.attitude);
  RateControl rate(cp.rate, 1000.0, Eigen::Vector3d(0.1255, 0.0505, 0.0790).asDiagonal());
  PointMass body;
  test::CountAllocations guard;
  for (int k = 0; k < 2000; ++k) {
    if (k % kPosDecimation == 0) {
      PositionState s;
      s.p_N = body.p;
      s.v_N = body.v;
      pc.set_state(s);
      TrajectorySetpoint sp;
      sp.p_N = Vector3d(1.0, 2.0, -1.0);
      sp.v_N = Vector3d(0.5, 0.0, 0.0);
      pc.set_setpoint(sp);
      pc.update(kPosDecimation * kDt);
    }
    if (k % 4 == 0) att.set_attitude_setpoint(pc.attitude_setpoint());
    const Vector3d w_sp = att.update(pc.attitude_setpoint().q_NB_d);
    rate.update(Vector3d(0.1, -0.2, 0.05), w_sp, kDt);
    body.step(thrust_force(pc.attitude_setpoint()), kDt);
  }
  guard.stop();
  EXPECT_EQ(guard.counts().total(), 0u);
}

}  // namespace
}  // namespace hongsim::control
