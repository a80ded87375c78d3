#pragma once
// Fires at a fixed rate against simulated time, in integer nanoseconds so that rates that
// do not divide the physics step (910 Hz against 10 kHz) neither drift nor accumulate
// rounding. A tick is taken on the first physics step at or after its due time.
#include <cmath>
#include <cstdint>

namespace hongsim {

class RateTimer {
 public:
  explicit RateTimer(double rate_hz) : rate_hz_(rate_hz) {}
  // The first due() call starts the timer at the first tick at or after its time: a host
  // that starts at t0 > 0 must not catch up on earlier ticks (one per physics step, which
  // would run its loop at the physics rate until it caught up).
  void reset() { started_ = false; }
  // True (once) when the k-th tick time k/rate has been reached at time t_s.
  bool due(double t_s) {
    const auto t_ns = static_cast<std::int64_t>(std::llround(t_s * 1e9));
    if (!started_) {
      k_ = static_cast<std::int64_t>(std::ceil(t_ns * 1e-9 * rate_hz_));
      while (k_ > 0 && tick_ns(k_ - 1) >= t_ns) --k_;
      while (tick_ns(k_) < t_ns) ++k_;
      started_ = true;
    }
    if (t_ns < tick_ns(k_)) return false;
    ++k_;
    return true;
  }
  double rate_hz() const { return rate_hz_; }

 private:
  std::int64_t tick_ns(std::int64_t k) const { return std::llround(k * 1e9 / rate_hz_); }
  double rate_hz_;
  std::int64_t k_ = 0;
  bool started_ = false;
};

}  // namespace hongsim
