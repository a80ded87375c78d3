#include "physics/esc_lag.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hongsim {

EscLag::EscLag(double tau_s, double dt_s) : tau_s_(tau_s) {
  if (!(tau_s >= 0) || !std::isfinite(tau_s) || !(dt_s > 0) || !std::isfinite(dt_s)) {
    std::ostringstream os;
    os << "esc_lag: tau_s = " << tau_s << " must be >= 0 and dt = " << dt_s << " > 0";
    throw std::invalid_argument(os.str());
  }
  if (on()) {
    const double x = dt_s / tau_s;
    decay_ = std::exp(-x);
    mean_decay_ = -std::expm1(-x) / x;
  }
}

}  // namespace hongsim
