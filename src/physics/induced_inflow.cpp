#include "physics/induced_inflow.h"

#include <algorithm>
#include <cmath>

namespace hongsim {
namespace {
constexpr double kMinMassFlow = 1e-3;  // keeps V_T, V > 0 at zero thrust
constexpr double kMinOmega = 20.0;     // rad/s: below, no meaningful wake (spin-up)
}  // namespace

double hover_induced_velocity(double thrust_n, double rho, double radius_m) {
  return std::sqrt(std::max(thrust_n, 0.0) / (2 * rho * M_PI * radius_m * radius_m));
}

void advance_inflow(InflowModel model, double rho, double R, double omega,
                    const RotorAirLoads& loads, double dt, InflowState& s) {
  omega = std::fabs(omega);
  if (omega < kMinOmega) {
    s = {0.0, {0.0, 0.0}};
    return;
  }
  const double tip_speed = omega * R;
  const double area = M_PI * R * R;
  const double c_t = loads.thrust_n / (rho * area * tip_speed * tip_speed);
  const double mu = loads.edgewise_m_s / tip_speed;
  const double lambda_c = loads.climb_m_s / tip_speed;
  double lambda0 = s.v0_m_s / tip_speed;

  if (model == InflowModel::kUniform) {
    // Newton on f(l0) = 2 l0 sqrt(mu^2 + (lc + l0)^2) - C_T, from the previous value.
    for (int it = 0; it < 4; ++it) {
      const double lam = lambda_c + lambda0;
      const double vt = std::max(std::sqrt(mu * mu + lam * lam), kMinMassFlow);
      const double f = 2 * lambda0 * vt - c_t;
      const double df = 2 * vt + 2 * lambda0 * lam / vt;
      lambda0 -= f / std::max(df, kMinMassFlow);
    }
    s.v0_m_s = lambda0 * tip_speed;
    s.w_R[0] = s.w_R[1] = 0.0;
    return;
  }

  const double lam = lambda_c + lambda0;
  const double v_t = std::max(std::sqrt(mu * mu + lam * lam), kMinMassFlow);
  const double v_h = std::max((mu * mu + lam * (lam + lambda0)) / v_t, kMinMassFlow);
  const double dpsi = omega * dt;
  lambda0 += dpsi * (3 * M_PI / 8) * (c_t - 2 * v_t * lambda0);
  s.v0_m_s = lambda0 * tip_speed;
  for (int i = 0; i < 2; ++i) {
    const double c1 = loads.moment1_R[i] / (rho * area * tip_speed * tip_speed * R);
    double lambda1 = s.w_R[i] / tip_speed;
    lambda1 += dpsi * (45 * M_PI / 16) * (c1 - 0.5 * v_h * lambda1);
    s.w_R[i] = lambda1 * tip_speed;
  }
}

}  // namespace hongsim
