// The figure of eight's setpoints are consistent with themselves: velocity and acceleration
// are the derivatives of position, and with yaw along the velocity the yaw-rate
// feed-forward is the derivative of the yaw setpoint (two implementations compared).
#include <gtest/gtest.h>

#include <cmath>

#include "fsw/trajectory.h"

namespace hongsim {
namespace {

Trajectory figure8() {
  TrajectorySpec spec;
  spec.type = "figure8";
  spec.yaw_along_velocity = true;
  return Trajectory(spec, "position", Eigen::Vector3d(0, 0, 1), 0.0);
}

double wrap(double a) { return std::remainder(a, 2 * M_PI); }

TEST(FswTrajectory, FigureEightDerivativesAndYawRateFeedForwardAreConsistent) {
  const Trajectory tr = figure8();
  const double h = 1e-5;
  int turning = 0;
  for (double t = 2.5; t < 34.0; t += 0.137) {
    const TrajectorySetpoint sp = tr.at(t), a = tr.at(t - h), b = tr.at(t + h);
    const Eigen::Vector3d v_fd = (b.p_N - a.p_N) / (2 * h), a_fd = (b.v_N - a.v_N) / (2 * h);
    EXPECT_LT((v_fd - sp.v_N).norm(), 1e-6 * (1 + sp.v_N.norm())) << "t " << t;
    EXPECT_LT((a_fd - sp.a_N).norm(), 1e-4 * (1 + sp.a_N.norm())) << "t " << t;
    if (sp.v_N.head<2>().norm() < 0.3) continue;  // the yaw holds below 0.2 m/s
    const double yawspeed_fd = wrap(b.yaw - a.yaw) / (2 * h);
    EXPECT_NEAR(sp.yawspeed, yawspeed_fd, 1e-4 * (1 + std::fabs(yawspeed_fd))) << "t " << t;
    turning += std::fabs(sp.yawspeed) > 1.0;
  }
  EXPECT_GT(turning, 20);  // the feed-forward matters: the heading turns at > 1 rad/s often
}

// The cruise: level, along the start heading, the speed rising smoothly to `speed` over
// accel_time; velocity and acceleration are the derivatives of position.
TEST(FswTrajectory, CruiseAcceleratesSmoothlyAlongTheHeading) {
  TrajectorySpec spec;
  spec.type = "cruise";
  spec.start_s = 2.0;
  spec.speed = 9.0;
  spec.accel_s = 5.0;
  const double yaw = 90 * M_PI / 180;  // east
  const Trajectory tr(spec, "position", Eigen::Vector3d(1, 2, 5), yaw);
  const double h = 1e-5;
  for (double t = 0.0; t < 12.0; t += 0.093) {
    const TrajectorySetpoint sp = tr.at(t), a = tr.at(t - h), b = tr.at(t + h);
    EXPECT_LT(((b.p_N - a.p_N) / (2 * h) - sp.v_N).norm(), 1e-6 * (1 + sp.v_N.norm())) << "t " << t;
    EXPECT_LT(((b.v_N - a.v_N) / (2 * h) - sp.a_N).norm(), 1e-4 * (1 + sp.a_N.norm())) << "t " << t;
    EXPECT_NEAR(sp.yaw, yaw, 1e-12);
    EXPECT_NEAR(sp.v_N.x(), 0.0, 1e-9);  // along the heading only, level
    EXPECT_NEAR(sp.v_N.z(), 0.0, 1e-12);
    EXPECT_NEAR(sp.p_N.z(), tr.at(0).p_N.z(), 1e-12);
  }
  EXPECT_EQ(tr.at(1.9).v_N.norm(), 0.0);
  EXPECT_NEAR(tr.at(7.0).v_N.y(), 9.0, 1e-12);
  // Distance: half the acceleration phase at full speed, then 9 m per second.
  EXPECT_NEAR(tr.at(10.0).p_N.y() - tr.at(0).p_N.y(), 9.0 * (2.5 + 3.0), 1e-9);
}

TEST(FswTrajectory, NoYawRateFeedForwardWithoutYawAlongVelocity) {
  TrajectorySpec spec;
  spec.type = "figure8";
  const Trajectory tr(spec, "position", Eigen::Vector3d(0, 0, 1), 0.3);
  for (double t = 3.0; t < 20.0; t += 0.5) {
    EXPECT_EQ(tr.at(t).yawspeed, 0.0);
    EXPECT_EQ(tr.at(t).yaw, 0.3);
  }
}

}  // namespace
}  // namespace hongsim
