// encoder.filter_delay_s: the AS5600's slow filter delays the reported angle. At constant
// speed a reading lags the undelayed one by omega * delay (to one quantisation step); at 0
// the encoder is exactly the undelayed one; the delay is read from the model.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "sensors/encoder.h"
#include "sensors/sensor_config.h"
#include "sim/model.h"
#include "sim/params.h"
#include "support/alloc_counter.h"

namespace hongsim {
namespace {

constexpr double kDt = 1e-4;
constexpr double kQuantum = 2.0 * M_PI / 4096;

double wrap_pi(double a) { return std::remainder(a, 2.0 * M_PI); }

EncoderParams with_delay(double delay_s) {
  EncoderParams p;
  p.offset_residual_rad = 0.0;
  p.filter_delay_s = delay_s;
  return p;
}

TEST(SensorsEncoderDelay, ConstantSpeedReadingLagsByOmegaTimesDelay) {
  const double omega = 2.0 * M_PI * 120.0;  // 754 rad/s: 1 ms of delay is 43 deg
  for (double delay : {0.286e-3, 1.1e-3, 2.2e-3, 2.5e-3}) {
    Encoder direct(with_delay(0.0)), delayed(with_delay(delay));
    EncoderReading r0, r1;
    int compared = 0;
    // The PWM latency depends on the count, so the two readings of one frame need not arrive
    // on the same step: keep the undelayed ones by frame.
    std::vector<double> direct_angle(400, std::nan("")), delayed_angle(400, std::nan(""));
    for (int k = 0; k < 3000; ++k) {
      const double t = k * kDt;
      const double angle = omega * t + 0.3;
      if (direct.update(angle, t, r0)) direct_angle.at(std::lround(r0.t_sample_s * 910.0)) = r0.angle_rad;
      if (delayed.update(angle, t, r1)) {
        if (r1.t_sample_s >= delay) {
          // The angle of delay ago, quantised (floor): within one quantum below it.
          const double err = wrap_pi(omega * (r1.t_sample_s - delay) + 0.3 - r1.angle_rad);
          EXPECT_GE(err, -1e-9) << delay << " t " << r1.t_sample_s;
          EXPECT_LT(err, kQuantum + 1e-9) << delay << " t " << r1.t_sample_s;
        } else {
          EXPECT_EQ(r1.count, delayed.quantise(0.3));  // before the start the rotor rested there
        }
        if (r1.t_sample_s >= delay) delayed_angle.at(std::lround(r1.t_sample_s * 910.0)) = r1.angle_rad;
      }
    }
    // Against the undelayed reading of the same frame: omega * delay behind.
    for (std::size_t k = 0; k < direct_angle.size(); ++k) {
      if (std::isnan(direct_angle[k]) || std::isnan(delayed_angle[k])) continue;
      EXPECT_LE(std::fabs(wrap_pi(direct_angle[k] - delayed_angle[k] - omega * delay)), kQuantum + 1e-9) << k;
      ++compared;
    }
    EXPECT_GT(compared, 50) << delay;
  }
}

TEST(SensorsEncoderDelay, ZeroDelayIsThePlainEncoder) {
  EncoderParams plain;
  EncoderParams zero = plain;
  zero.filter_delay_s = 0.0;
  Encoder a(plain), b(zero);
  EncoderReading ra, rb;
  for (int k = 0; k < 5000; ++k) {
    const double t = k * kDt;
    const double angle = 600 * t + 40 * t * t + 0.2 * std::sin(2 * M_PI * 95 * t);
    const bool ya = a.update(angle, t, ra), yb = b.update(angle, t, rb);
    ASSERT_EQ(ya, yb) << k;
    if (ya) {
      ASSERT_EQ(ra.count, rb.count);
      ASSERT_EQ(ra.t_sample_s, rb.t_sample_s);
      ASSERT_EQ(ra.t_available_s, rb.t_available_s);
    }
  }
}

TEST(SensorsEncoderDelay, DelayBeyondItsHistoryIsAnError) {
  Encoder enc(with_delay(2.5e-3));
  EncoderReading r;
  const double dt = 1e-6;  // 2500 steps of delay, more than the history keeps
  EXPECT_THROW(
      for (int k = 0; k < 5000; ++k) enc.update(700 * k * dt, k * dt, r), std::runtime_error);
  EncoderParams bad = with_delay(-1e-3);
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(SensorsEncoderDelay, ReadFromTheModelAndAllocationFree) {
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  EXPECT_EQ(encoder_params_from_model(m.get()).filter_delay_s, 0.0);  // bundled: off
  set_param(m.get(), "encoder.filter_delay_s", {1.1e-3});
  Encoder enc(encoder_params_from_model(m.get()));
  EXPECT_EQ(enc.params().filter_delay_s, 1.1e-3);
  EncoderReading r;
  for (int k = 0; k < 100; ++k) enc.update(700 * k * kDt, k * kDt, r);
  test::CountAllocations count;
  int readings = 0;
  for (int k = 100; k < 10000; ++k) readings += enc.update(700 * k * kDt, k * kDt, r);
  count.stop();
  EXPECT_EQ(count.counts().total(), 0u);
  EXPECT_GT(readings, 800);
}

}  // namespace
}  // namespace hongsim
