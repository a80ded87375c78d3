#pragma once
// Named effect "steady_wind" (wind.steady_m_s, world frame): a constant wind everywhere,
// added to whatever field the host sets (fans, gusts, turbulence). Simulation wraps the
// host's field in it when the wind is non-zero, so every aerodynamic effect, in flight and
// on the stand, sees the sum; at 0 0 0 the host's field is used directly (bit-identical).
#include <array>

#include "sim/environment.h"

namespace hongsim {

class SteadyWind final : public WindField {
 public:
  SteadyWind(std::array<double, 3> v_W, const WindField* base) : v_W_(v_W), base_(base) {}
  void set_base(const WindField* base) { base_ = base; }
  const std::array<double, 3>& steady_W() const { return v_W_; }
  bool on() const { return v_W_[0] != 0.0 || v_W_[1] != 0.0 || v_W_[2] != 0.0; }
  void velocity_W(const double p_W[3], double t, double v_W[3]) const override {
    base_->velocity_W(p_W, t, v_W);
    v_W[0] += v_W_[0];
    v_W[1] += v_W_[1];
    v_W[2] += v_W_[2];
  }

 private:
  std::array<double, 3> v_W_;
  const WindField* base_;
};

}  // namespace hongsim
