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
  void reset() { k_ = 0; }
  // True (once) when the k-th tick time k/rate has been reached at time t_s.
  bool due(double t_s) {
    const auto t_ns = static_cast<std::int64_t>(std::llround(t_s * 1e9));
    const auto tick_ns = static_cast<std::int64_t>(std::llround(k_ * 1e9 / rate_hz_));
    if (t_ns < tick_ns) return false;
    ++k_;
    return true;
  }
  double rate_hz() const { return rate_hz_; }

 private:
  double rate_hz_;
  std::int64_t k_ = 0;
};

}  // namespace hongsim
