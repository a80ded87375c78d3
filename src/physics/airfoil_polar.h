#pragma once
// Section lift/drag polar over the full angle-of-attack circle: linear lift with quadratic
// profile drag before stall, flat-plate normal force (optionally Viterna's) after, blended
// smoothly across stall
// (the PX4 SIH / Gazebo LiftDrag family, parameterised from low-Re section data).
// Tabulated at load so the per-element cost in the step loop is one lookup.
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>

namespace hongsim {

struct AirfoilPolarParams {
  double cl0, cl_alpha, alpha_stall_rad, stall_width_rad, cd0, cd2, cd90;
  // Separated branch: false = flat plate, normal force cd90 sin(alpha) (PX4 SIH); true =
  // Viterna & Corrigan (1982): the plate plus the terms that keep lift and drag continuous at
  // stall, K_L cos^2(a)/sin(a) and K_D cos(a), fading to the plate at 90 deg (the post-stall
  // plateau of real wings; AirfoilPrep/AeroDyn's extrapolation). Reversed flow stays plate.
  bool viterna = false;
  static AirfoilPolarParams from_model(const mjModel* m, const char* prefix);
};

struct LiftDrag { double cl, cd; };

// The analytic polar (exact, slower): used to build the table and by tests.
LiftDrag airfoil_polar(const AirfoilPolarParams& p, double alpha_rad);
// The polar's blend weight of the separated (flat-plate) regime: a logistic in |alpha|
// around the stall angle.
double stall_weight(const AirfoilPolarParams& p, double alpha_rad);
// Centre of pressure of a flat plate, fraction of the chord from the leading edge: 0.325 c
// just past stall to 0.5 c at 90 deg (Khan & Nahon's fit to plate data, as in PX4 SIH); in
// reversed flow (|alpha| > 90 deg) measured from the trailing edge.
double flat_plate_centre_of_pressure(double alpha_rad);

// A function of the angle of attack over the full circle, tabulated at load (0.125 deg
// spacing over [-pi, pi]) and interpolated linearly: one lookup in the step loop.
class AngleTable {
 public:
  static constexpr int kSize = 2881;
  static constexpr double kInvStep = (kSize - 1) / (2 * M_PI);
  static double angle(int i) { return -M_PI + i / kInvStep; }  // the i-th node
  // Interval and fraction of alpha in [-pi, pi] (clamped to the table).
  struct Node { int i; double f; };
  static Node locate(double alpha_rad) {
    const double x = (alpha_rad + M_PI) * kInvStep;
    int i = static_cast<int>(x);
    i = i < 0 ? 0 : (i > kSize - 2 ? kSize - 2 : i);
    return {i, x - i};
  }

  template <class F>
  explicit AngleTable(F f) {
    for (int i = 0; i < kSize; ++i) v_[i] = f(angle(i));
  }
  double operator()(double alpha_rad) const {
    const Node n = locate(alpha_rad);
    return v_[n.i] + n.f * (v_[n.i + 1] - v_[n.i]);
  }

 private:
  std::array<double, kSize> v_;
};

class AirfoilPolarTable {
 public:
  explicit AirfoilPolarTable(const AirfoilPolarParams& p);
  // alpha in [-pi, pi]; linear interpolation on AngleTable's nodes.
  LiftDrag operator()(double alpha_rad) const {
    const AngleTable::Node n = AngleTable::locate(alpha_rad);
    return {cl_[n.i] + n.f * (cl_[n.i + 1] - cl_[n.i]), cd_[n.i] + n.f * (cd_[n.i + 1] - cd_[n.i])};
  }

 private:
  std::array<double, AngleTable::kSize> cl_, cd_;
};

}  // namespace hongsim
