// Elevon servo: 50 Hz PWM latching, slew-rate limit, deadband, deflection limits.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/servo.h"

namespace hongsim {
namespace {

constexpr double kDt = 1e-4;  // physics step

// Runs the servo with a command schedule cmd(t) from t0 for n steps (time accumulated by
// addition, as mjData->time is); returns the final time.
template <class Cmd>
double run(const ServoParams& p, ServoState& s, double t0, int n, Cmd cmd) {
  double t = t0;
  for (int k = 0; k < n; ++k) {
    servo_step(p, s, cmd(t), t, kDt);
    t += kDt;
  }
  return t;
}

TEST(PhysicsServo, DefaultsFromDatasheet) {
  ServoParams p;
  EXPECT_NO_THROW(p.validate());
  EXPECT_NEAR(p.rate_limit_rad_s, (M_PI / 3.0) / 0.08, 1e-3);  // 0.08 s / 60°
  EXPECT_NEAR(p.deadband_rad, 0.1 * M_PI / 180.0, 1e-6);
  EXPECT_NEAR(p.max_rad, M_PI / 6.0, 1e-9);
}

TEST(PhysicsServo, LatchesOnlyAtPwmFrames) {
  ServoParams p;
  ServoState s = servo_initial_state(p, 0.0);
  // Frame at t = 0 latches 0.1; a change to -0.2 at 5 ms has no effect until t = 20 ms.
  auto cmd = [](double t) { return t < 0.005 ? 0.1 : -0.2; };
  double t = run(p, s, 0.0, 200, cmd);  // steps at 0 .. 19.9 ms
  EXPECT_DOUBLE_EQ(s.latched_cmd_rad, 0.1);
  EXPECT_NEAR(s.position_rad, 0.1 - p.deadband_rad, 1e-12);  // settled on the old command
  EXPECT_NEAR(s.next_frame_time_s, 0.02, 1e-12);
  t = run(p, s, t, 1, cmd);  // the step at t = 20 ms latches
  EXPECT_DOUBLE_EQ(s.latched_cmd_rad, -0.2);
  EXPECT_LT(s.position_rad, 0.1 - p.deadband_rad);
  EXPECT_NEAR(s.next_frame_time_s, 0.04, 1e-12);
  // Frames stay on the 20 ms grid over a long run (no drift from accumulated time).
  int frames = 0;
  double last = s.latched_cmd_rad;
  for (int k = 0; k < 50000; ++k) {  // 5 s with a command that changes every step
    servo_step(p, s, 0.001 * (k % 7), t, kDt);
    if (s.latched_cmd_rad != last) ++frames;
    last = s.latched_cmd_rad;
    t += kDt;
  }
  EXPECT_NEAR(frames, 250, 1);
}

TEST(PhysicsServo, RateLimitSlope) {
  ServoParams p;
  ServoState s = servo_initial_state(p, -0.2);
  run(p, s, 0.0, 100, [](double) { return 0.3; });  // 10 ms
  EXPECT_NEAR(s.position_rad, -0.2 + p.rate_limit_rad_s * 0.01, 1e-9);
  // 0.5 rad at 13.09 rad/s takes 38 ms; settles deadband short of the command.
  run(p, s, 0.01, 400, [](double) { return 0.3; });
  EXPECT_NEAR(s.position_rad, 0.3 - p.deadband_rad, 1e-12);
}

TEST(PhysicsServo, Deadband) {
  ServoParams p;
  ServoState s = servo_initial_state(p, 0.05);
  // A command within the deadband does nothing.
  run(p, s, 0.0, 500, [&](double) { return 0.05 + 0.9 * p.deadband_rad; });
  EXPECT_DOUBLE_EQ(s.position_rad, 0.05);
  run(p, s, 0.05, 500, [&](double) { return 0.05 - 0.9 * p.deadband_rad; });
  EXPECT_DOUBLE_EQ(s.position_rad, 0.05);
  // Beyond it, the servo moves only the excess.
  run(p, s, 0.1, 500, [&](double) { return 0.05 + 3.0 * p.deadband_rad; });
  EXPECT_NEAR(s.position_rad, 0.05 + 2.0 * p.deadband_rad, 1e-12);
}

TEST(PhysicsServo, DeflectionLimits) {
  ServoParams p;
  ServoState s = servo_initial_state(p, 2.0);
  EXPECT_DOUBLE_EQ(s.position_rad, p.max_rad);
  run(p, s, 0.0, 2000, [](double) { return -5.0; });
  EXPECT_DOUBLE_EQ(s.latched_cmd_rad, p.min_rad);
  EXPECT_NEAR(s.position_rad, p.min_rad + p.deadband_rad, 1e-12);
  EXPECT_GE(s.position_rad, p.min_rad);
}

TEST(PhysicsServo, ValidateRejectsBadParameters) {
  ServoParams p;
  p.update_hz = 0.0;
  try {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("update_hz = 0"), std::string::npos) << e.what();
  }
  ServoParams q;
  q.max_rad = q.min_rad;
  EXPECT_THROW(q.validate(), std::invalid_argument);
  ServoParams r;
  r.deadband_rad = -1e-3;
  EXPECT_THROW(r.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace hongsim
