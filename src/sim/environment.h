#pragma once
// The air around the vehicle: wind fields queried by the aerodynamic effects.
#include <array>

namespace hongsim {

class WindField {
 public:
  virtual ~WindField() = default;
  // Air velocity in the world frame at point p_W and time t (s).
  virtual void velocity_W(const double p_W[3], double t, double v_W[3]) const = 0;
};

class UniformWind final : public WindField {
 public:
  explicit UniformWind(std::array<double, 3> v_W = {0, 0, 0}) : v_W_(v_W) {}
  void set(std::array<double, 3> v_W) { v_W_ = v_W; }
  void velocity_W(const double*, double, double v_W[3]) const override {
    v_W[0] = v_W_[0]; v_W[1] = v_W_[1]; v_W[2] = v_W_[2];
  }

 private:
  std::array<double, 3> v_W_;
};

}  // namespace hongsim
