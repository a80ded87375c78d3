#pragma once
// Lab fans as axisymmetric turbulent jets (paper §IV-C: ~4.5 m/s at 1 m from the fans).
//
// A fan jet has a potential core of length x_c = core_length_diameters * d in which the
// centreline speed stays at the exit velocity U0, then spreads linearly, with the half-
// velocity radius
//     b(x) = d/2 + S (x - x_c)        (x > x_c; b = d/2 in the core)
// and a centreline decay that conserves the axial momentum flux of the self-similar jet
// (u_c b = const):
//     u_c(x) = U0 (d/2) / b(x)        i.e. u_c ∝ 1/(x - x_v), virtual origin x_v = x_c - d/(2S),
// and a Gaussian radial profile u(x, r) = u_c(x) exp(-ln2 (r/b)^2) along the jet axis.
// S = 0.1: round free jets spread at dr_1/2/dx ≈ 0.094 (Hussein, Capp & George 1994; Pope,
// Turbulent Flows §5.1); a fan's swirl and hub wake spread it slightly faster. The core of a
// fan jet is shorter than a nozzle's ~5 d for the same reasons: 2 d (estimate for axial
// floor fans). Only the axial velocity is modelled (entrainment inflow and swirl are
// neglected); behind the exit plane the fan induces nothing. The wind front reaches a point
// at once when the fan switches (no transport delay): fans ramp over `ramp_s` instead.
#include <array>
#include <limits>
#include <vector>

#include "sim/environment.h"

namespace hongsim {

struct FanJet {
  std::array<double, 3> position_W{0, 0, 0};   // centre of the exit plane, m
  std::array<double, 3> direction_W{1, 0, 0};  // jet axis (normalised by FanWind)
  double exit_diameter_m = 0.45;               // 18-inch floor fan (estimate)
  double exit_velocity_m_s = 4.7;
  double core_length_diameters = 2.0;
  double spread_rate = 0.1;
  // Switching: the exit velocity ramps linearly 0 -> U0 over [t_on, t_on + ramp_s] and back
  // to 0 over [t_off, t_off + ramp_s]. Defaults: always on.
  double t_on_s = -std::numeric_limits<double>::infinity();
  double t_off_s = std::numeric_limits<double>::infinity();
  double ramp_s = 0.0;
};

// Centreline speed / exit velocity at axial distance x (m) from the exit plane.
double fan_centreline_ratio(const FanJet& jet, double x_m);
// Half-velocity radius b(x), m.
double fan_half_width(const FanJet& jet, double x_m);
// Switching envelope in [0, 1] at time t.
double fan_envelope(const FanJet& jet, double t_s);

// A fan whose exit velocity is chosen so that the centreline speed at `distance_m` is
// `speed_m_s` (the paper quotes ~4.5 m/s at 1 m).
FanJet calibrated_fan_jet(std::array<double, 3> position_W, std::array<double, 3> direction_W,
                          double exit_diameter_m = 0.45, double speed_m_s = 4.5,
                          double distance_m = 1.0);

class FanWind final : public WindField {
 public:
  FanWind() = default;
  explicit FanWind(std::vector<FanJet> jets);  // validates; throws naming the bad jet
  void add(FanJet jet);
  const std::vector<FanJet>& jets() const { return jets_; }
  void velocity_W(const double p_W[3], double t, double v_W[3]) const override;

 private:
  std::vector<FanJet> jets_;
};

}  // namespace hongsim
