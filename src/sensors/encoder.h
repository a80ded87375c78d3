#pragma once
// AS5600 magnetic rotor-angle encoder read as 910 Hz PWM (paper; HKU PULSAR).
//
// The AS5600 samples the magnet angle once per PWM frame and encodes it as the high time
// of that frame: 128 clocks of header + count·4095/(2^bits − 1) clocks of data, then the
// low tail; 4351 clocks per frame. The flight controller timestamps the falling edge, so
// a reading is available (128 + count)/4351 frame periods after it was sampled (for 12
// bits): 0.03–1.0 ms at 910 Hz, i.e. up to ~48° of rotor angle at 135 rev/s, which the
// mixer's extrapolation must absorb.
//
// The chip's slow filter (datasheet SF settings) delays its output: with filter_delay_s > 0
// the angle sampled at frame k is the magnet's angle filter_delay_s before t_k (a pure
// delay, the filter's step-response delay), and so is every speed the flight software
// derives from successive readings; t_sample_s stays t_k, as the flight controller cannot
// tell. The delay is read from a short history of the angles the encoder was given.
//
// Parameters mirror the MJCF <custom> names encoder.* (mjcf/rotor.xml); note the MJCF gives
// the offset residual in degrees (encoder.offset_residual_deg) and this struct in radians.
#include <array>
#include <cstdint>

namespace hongsim {

struct EncoderParams {
  double rate_hz = 910.0;                   // PWM frame rate
  int bits = 12;                            // resolution
  double offset_residual_rad = 0.5 * 3.14159265358979323846 / 180.0;  // calibration residual
  bool pwm_latency = true;                  // availability at the PWM falling edge
  double filter_delay_s = 0.0;              // slow-filter delay; 0 = none (exact pass-through)

  // Throws std::invalid_argument naming the first out-of-range parameter.
  void validate() const;
};

struct EncoderReading {
  double angle_rad = 0.0;      // quantised, in [0, 2π)
  std::uint32_t count = 0;     // raw count, 0 .. 2^bits − 1
  double t_sample_s = 0.0;     // frame instant k/rate_hz at which the angle was sampled
  double t_available_s = 0.0;  // when the flight controller has it (its timestamp)
};

// Flight-side sensor: keeps its small frame-bookkeeping state inside (no RNG, no heap).
class Encoder {
 public:
  explicit Encoder(const EncoderParams& params);  // validates

  // Back to t = 0: the next frame is k = 0, nothing pending, no angle history.
  void reset();

  // Call once per physics step with the true rotor angle (any real value; wrapped here)
  // at time t_s. Samples at each frame instant t_k = k/rate_hz — the angle at t_k is
  // interpolated between this step and the previous one (shortest way round, valid while
  // the rotor turns less than half a revolution per step) — and returns true, filling out,
  // on the first step with t_s ≥ t_available. If a step spans several frames only the
  // latest is sampled. O(1), no allocation; with a filter delay, O(delay/step) and the
  // delay must span fewer than kHistory steps (else std::runtime_error). Before the first
  // call the rotor is taken to have rested at its first angle.
  bool update(double true_angle_rad, double t_s, EncoderReading& out);

  // The rotor's angle was moved by delta_rad between two update() calls (a replay putting the
  // model's rotor in phase with a record): the angles remembered and a reading still in flight
  // move with it, so the shift is not seen as motion.
  void shift(double delta_rad);

  const EncoderParams& params() const { return params_; }
  static constexpr int kHistory = 256;  // angles kept for the filter delay (2.5 ms at dt >= 10 us)

  // Quantisation and latency as pure functions (for the mixer's compensation and tests).
  std::uint32_t quantise(double angle_rad) const;        // wraps, adds residual, floors
  double latency_s(std::uint32_t count) const;           // sample -> falling edge

 private:
  EncoderParams params_;
  double counts_per_rev_;
  std::int64_t next_frame_ = 0;
  bool has_prev_ = false;
  double prev_angle_rad_ = 0.0;
  double prev_t_s_ = 0.0;
  bool pending_ = false;
  EncoderReading pending_reading_{};
  double pending_angle_rad_ = 0.0;  // the pending reading's angle before quantisation
  // Filter-delay history (used only when filter_delay_s > 0): a ring of (t, angle).
  std::array<double, kHistory> hist_t_{}, hist_angle_{};
  int hist_newest_ = -1, hist_count_ = 0;
  void remember(double angle_rad, double t_s);
  double angle_at(double t_s) const;  // interpolated in the history
};

}  // namespace hongsim
