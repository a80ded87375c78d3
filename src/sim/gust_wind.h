#pragma once
// Spatially uniform wind disturbances in time: a schedule of gusts (steps and ramps), and
// Dryden turbulence generated deterministically from a seed.
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "sim/environment.h"

namespace hongsim {

// One gust: the velocity rises linearly from 0 to velocity_W over rise_s (0 = a step) from
// t_start_s, holds for hold_s (infinity = stays), and falls linearly back over fall_s.
struct Gust {
  double t_start_s = 0.0;
  double rise_s = 0.0;
  double hold_s = std::numeric_limits<double>::infinity();
  double fall_s = 0.0;
  std::array<double, 3> velocity_W{0, 0, 0};
};

double gust_envelope(const Gust& g, double t_s);  // in [0, 1]

class GustWind final : public WindField {
 public:
  GustWind() = default;
  explicit GustWind(std::vector<Gust> gusts);  // validates; throws naming the bad gust
  void add(const Gust& g);
  void velocity_W(const double p_W[3], double t, double v_W[3]) const override;

 private:
  std::vector<Gust> gusts_;
};

// Dryden turbulence (MIL-F-8785C spectra) along the three world axes, frozen and uniform
// in space (the aircraft is small against the scale lengths), convected past the aircraft
// at `convection_speed_m_s` (the mean wind, or the airspeed): component i has the
// first-order Dryden spectrum on x (longitudinal, along the mean wind) and the second-order
// one on y and z. The time series is generated once at construction by filtering seeded
// Gaussian white noise (SplitMix64 + Box-Muller: bit-identical for a seed on any platform)
// through the exactly discretised (zero-order-hold) filters, scaled so the stationary
// variance of the discrete process equals sigma^2, and linearly interpolated in time.
// Beyond `duration_s` the last sample holds.
struct DrydenParams {
  std::array<double, 3> sigma_m_s{0.5, 0.5, 0.3};
  std::array<double, 3> scale_length_m{20, 20, 5};
  double convection_speed_m_s = 2.0;
  double duration_s = 60.0;
  double sample_dt_s = 0.002;
  std::uint64_t seed = 1;
};

class DrydenTurbulence final : public WindField {
 public:
  explicit DrydenTurbulence(const DrydenParams& p);
  void velocity_W(const double p_W[3], double t, double v_W[3]) const override;
  const DrydenParams& params() const { return p_; }
  // The generated series of component i (for tests).
  const std::vector<double>& samples(int i) const { return series_[i]; }

 private:
  DrydenParams p_;
  std::array<std::vector<double>, 3> series_;
};

}  // namespace hongsim
