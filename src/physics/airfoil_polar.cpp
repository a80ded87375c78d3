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
  const double cl_attached = p.cl0 + p.cl_alpha * a;
  const double cd_attached = p.cd0 + p.cd2 * a * a;
  // Separated flow: flat plate normal force cd90*sin(a), resolved into lift and drag.
  const double s = std::sin(a), c = std::cos(a);
  const double cl_plate = p.cd90 * s * c;
  const double cd_plate = p.cd0 + p.cd90 * s * s;
  const double sigma = stall_weight(p, a);
  return {(1 - sigma) * cl_attached + sigma * cl_plate,
          (1 - sigma) * cd_attached + sigma * cd_plate};
}

double stall_weight(const AirfoilPolarParams& p, double a) {
  return 1.0 / (1.0 + std::exp(-(std::fabs(a) - p.alpha_stall_rad) / p.stall_width_rad));
}

double flat_plate_centre_of_pressure(double alpha_rad) {
  const double a = std::fabs(alpha_rad);
  return a <= 0.5 * M_PI ? 0.325 + 0.175 * (2 * a / M_PI) : 1.0 - (0.325 + 0.175 * (2 * (M_PI - a) / M_PI));
}

AirfoilPolarTable::AirfoilPolarTable(const AirfoilPolarParams& p)
    : inv_step_((kSize - 1) / (2 * M_PI)) {
  for (int i = 0; i < kSize; ++i) {
    const LiftDrag ld = airfoil_polar(p, -M_PI + i / inv_step_);
    cl_[i] = ld.cl;
    cd_[i] = ld.cd;
  }
}

}  // namespace hongsim
