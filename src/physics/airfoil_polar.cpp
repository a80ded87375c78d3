#include "physics/airfoil_polar.h"

#include <string>

#include "sim/params.h"

namespace hongsim {

AirfoilPolarParams AirfoilPolarParams::from_model(const mjModel* m, const char* prefix) {
  const std::string p(prefix);
  const double deg = M_PI / 180.0;
  return {param(m, p + ".cl0"),
          param(m, p + ".cl_alpha"),
          param(m, p + ".alpha_stall_deg") * deg,
          param(m, p + ".stall_width_deg") * deg,
          param(m, p + ".cd0"),
          param(m, p + ".cd2"),
          param(m, p + ".cd90")};
}

LiftDrag airfoil_polar(const AirfoilPolarParams& p, double a) {
  // Attached flow, valid near |alpha| < stall.
  auto attached = [&p](double x) { return LiftDrag{p.cl0 + p.cl_alpha * x, p.cd0 + p.cd2 * x * x}; };
  // Separated flow: flat plate normal force cd90*sin(a), resolved into lift and drag.
  auto plate = [&p](double x) {
    const double s = std::sin(x), c = std::cos(x);
    return LiftDrag{p.cd90 * s * c, p.cd0 + p.cd90 * s * s};
  };
  LiftDrag separated = plate(a);
  if (p.viterna && std::fabs(a) <= 0.5 * M_PI) {
    const double as = std::copysign(p.alpha_stall_rad, a);  // the stall on this side
    if (std::fabs(a) < p.alpha_stall_rad) {
      separated = attached(a);  // Viterna's curve starts at stall
    } else {
      // K_L, K_D: the plate plus these terms meets the attached polar at the stall angle.
      const LiftDrag at_stall = attached(as), plate_stall = plate(as);
      const double ss = std::sin(as), cs = std::cos(as);
      const double k_l = (at_stall.cl - plate_stall.cl) * ss / (cs * cs);
      const double k_d = (at_stall.cd - plate_stall.cd) / cs;
      const double s = std::sin(a), c = std::cos(a);
      separated.cl += k_l * c * c / s;
      separated.cd += k_d * c;
    }
  }
  const LiftDrag at = attached(a);
  const double sigma = stall_weight(p, a);
  return {(1 - sigma) * at.cl + sigma * separated.cl, (1 - sigma) * at.cd + sigma * separated.cd};
}

double stall_weight(const AirfoilPolarParams& p, double a) {
  return 1.0 / (1.0 + std::exp(-(std::fabs(a) - p.alpha_stall_rad) / p.stall_width_rad));
}

double flat_plate_centre_of_pressure(double alpha_rad) {
  const double a = std::fabs(alpha_rad);
  return a <= 0.5 * M_PI ? 0.325 + 0.175 * (2 * a / M_PI) : 1.0 - (0.325 + 0.175 * (2 * (M_PI - a) / M_PI));
}

AirfoilPolarTable::AirfoilPolarTable(const AirfoilPolarParams& p) {
  for (int i = 0; i < AngleTable::kSize; ++i) {
    const LiftDrag ld = airfoil_polar(p, AngleTable::angle(i));
    cl_[i] = ld.cl;
    cd_[i] = ld.cd;
  }
}

}  // namespace hongsim
