// AS5600 encoder read as 910 Hz PWM: frame rate, quantisation, PWM latency, offset residual.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sensors/encoder.h"

namespace hongsim {
namespace {

constexpr double kDt = 1e-4;                    // physics step
constexpr double kQuantum = 2.0 * M_PI / 4096;  // 12 bit
constexpr double kFrame = 1.0 / 910.0;

EncoderParams ideal() {
  EncoderParams p;
  p.offset_residual_rad = 0.0;
  return p;
}

TEST(SensorsEncoder, ReadingsAt910Hz) {
  Encoder enc(EncoderParams{});
  EncoderReading r;
  int readings = 0;
  double t = 0.0, last_sample = -1.0;
  const double omega = 2.0 * M_PI * 100.0;  // 100 rev/s
  for (int k = 0; k <= 10000; ++k) {  // t = 0 .. 1 s, accumulated as mjData->time is
    if (enc.update(omega * t, t, r)) {
      ++readings;
      EXPECT_GE(t + 1e-9, r.t_available_s);
      EXPECT_LT(t - kDt, r.t_available_s);  // delivered on the first step at or after it
      if (last_sample >= 0.0) {
        EXPECT_NEAR(r.t_sample_s - last_sample, kFrame, 1e-12);
      }
      last_sample = r.t_sample_s;
    }
    t += kDt;
  }
  EXPECT_NEAR(readings, 910, 1);
}

TEST(SensorsEncoder, QuantisationStep) {
  Encoder enc(ideal());
  EXPECT_EQ(enc.quantise(0.0), 0u);
  EXPECT_EQ(enc.quantise(100.7 * kQuantum), 100u);                // floor
  EXPECT_EQ(enc.quantise(100.0 * kQuantum + 1e-12), 100u);
  EXPECT_EQ(enc.quantise(-0.3 * kQuantum), 4095u);                // wrapped to [0, 2π)
  EXPECT_EQ(enc.quantise(4.0 * M_PI + 7.5 * kQuantum), 7u);
  EXPECT_EQ(enc.quantise(2.0 * M_PI - 1e-15), 4095u);
  // Readings are multiples of 2π/4096 and within one quantum below the truth.
  EncoderReading r;
  const double angle = 1.2345;
  ASSERT_TRUE(Encoder(EncoderParams{ideal().rate_hz, 12, 0.0, false}).update(angle, 0.0, r));
  EXPECT_NEAR(r.angle_rad / kQuantum, std::round(r.angle_rad / kQuantum), 1e-9);
  EXPECT_LE(r.angle_rad, angle);
  EXPECT_GT(r.angle_rad, angle - kQuantum);
  EXPECT_EQ(r.count, static_cast<std::uint32_t>(std::floor(angle / kQuantum)));
}

TEST(SensorsEncoder, PwmLatencyFormula) {
  Encoder enc(ideal());
  // Sample → falling edge = (128 + count)/4351 frames (12 bit: 4095·count/4095 = count).
  EXPECT_NEAR(enc.latency_s(0), 128.0 / 4351.0 * kFrame, 1e-15);
  EXPECT_NEAR(enc.latency_s(4095), 4223.0 / 4351.0 * kFrame, 1e-15);
  EXPECT_NEAR(enc.latency_s(2048), (128.0 + 2048.0) / 4351.0 * kFrame, 1e-15);
  // Through update(): a static angle of count 3000 sampled at t = 0 becomes available at
  // 0.7 ms, on the first 0.1 ms step at or after it.
  const double angle = 3000.5 * kQuantum;
  const double t_avail = (128.0 + 3000.0) / 4351.0 * kFrame;
  EncoderReading r;
  double t = 0.0;
  int steps = 0;
  while (!enc.update(angle, t, r)) {
    t += kDt;
    ASSERT_LT(++steps, 100);
  }
  EXPECT_EQ(r.count, 3000u);
  EXPECT_DOUBLE_EQ(r.t_sample_s, 0.0);
  EXPECT_NEAR(r.t_available_s, t_avail, 1e-15);
  EXPECT_GE(t + 1e-9, t_avail);
  EXPECT_LT(t - kDt, t_avail);
  // Without PWM latency the reading is there on the sampling step.
  Encoder direct(EncoderParams{910.0, 12, 0.0, false});
  ASSERT_TRUE(direct.update(angle, 0.0, r));
  EXPECT_DOUBLE_EQ(r.t_available_s, r.t_sample_s);
  EXPECT_FALSE(direct.update(angle, kDt, r));
}

TEST(SensorsEncoder, OffsetResidual) {
  EncoderParams p;
  p.offset_residual_rad = 0.5 * M_PI / 180.0;
  p.pwm_latency = false;
  Encoder enc(p);
  EncoderReading r;
  const double angle = 0.8;
  ASSERT_TRUE(enc.update(angle, 0.0, r));
  EXPECT_EQ(r.count, static_cast<std::uint32_t>(std::floor((angle + p.offset_residual_rad) / kQuantum)));
  // Wraps across 2π: an angle just below 2π plus the residual reads just above 0.
  Encoder wrap(p);
  ASSERT_TRUE(wrap.update(2.0 * M_PI - 0.001, 0.0, r));
  EXPECT_EQ(r.count, static_cast<std::uint32_t>(std::floor((p.offset_residual_rad - 0.001) / kQuantum)));
}

TEST(SensorsEncoder, SamplesAtFrameInstantsOfASpinningRotor) {
  // The angle is taken at t_k = k/910 (interpolated between physics steps), not at the
  // step after it: at 120 rev/s a 0.1 ms step is 4.3°, fifty quanta.
  Encoder enc(ideal());
  const double omega = 2.0 * M_PI * 120.0;
  EncoderReading r;
  double t = 0.0;
  int readings = 0;
  for (int k = 0; k < 2000; ++k) {
    if (enc.update(omega * t + 0.3, t, r)) {
      ++readings;
      double err = std::fmod(omega * r.t_sample_s + 0.3, 2.0 * M_PI) - r.angle_rad;
      if (err < -M_PI) err += 2.0 * M_PI;
      EXPECT_GE(err, -1e-9);
      EXPECT_LT(err, kQuantum + 1e-9);
    }
    t += kDt;
  }
  EXPECT_GT(readings, 170);
}

TEST(SensorsEncoder, ResetRestartsFrames) {
  Encoder enc(ideal());
  EncoderReading r;
  for (int k = 0; k < 100; ++k) enc.update(1.0, k * kDt, r);
  enc.reset();
  double t = 0.0;
  while (!enc.update(1.0, t, r)) t += kDt;
  EXPECT_DOUBLE_EQ(r.t_sample_s, 0.0);
}

TEST(SensorsEncoder, ValidateRejectsBadParameters) {
  EncoderParams p;
  p.bits = 0;
  try {
    Encoder enc(p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("bits = 0"), std::string::npos) << e.what();
  }
  EncoderParams q;
  q.rate_hz = 0.0;
  EXPECT_THROW(q.validate(), std::invalid_argument);
  EncoderParams o;
  o.offset_residual_rad = 4.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

// Encoder::shift: a rotor turned by delta between two updates (a stand replay put in phase with
// a record) reads, from the next frame on, exactly as an encoder that saw the turned rotor all
// along, with or without the slow filter's history: the turn is not seen as motion.
TEST(SensorsEncoder, ShiftIsTheTurnedRotorAllAlong) {
  for (double delay : {0.0, 1.5e-3}) {
    EncoderParams p;
    p.filter_delay_s = delay;
    Encoder shifted(p), turned(p);
    const double omega = 552.0, dt = 1e-4, delta = 0.73;
    EncoderReading a, b;
    int compared = 0;
    for (int k = 0; k < 400; ++k) {
      const double t = k * dt, theta = omega * t;
      if (k == 137) shifted.shift(delta);
      const bool ra = shifted.update(k < 137 ? theta : theta + delta, t, a);
      const bool rb = turned.update(theta + delta, t, b);
      if (k < 137 + 11) continue;  // a frame (1.1 ms) after the turn
      ASSERT_EQ(ra, rb) << "delay " << delay << " step " << k;
      if (ra) {
        EXPECT_EQ(a.count, b.count) << "delay " << delay << " step " << k;
        EXPECT_DOUBLE_EQ(a.t_available_s, b.t_available_s);
        ++compared;
      }
    }
    EXPECT_GT(compared, 20);
  }
}

}  // namespace
}  // namespace hongsim
