#include "physics/battery.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace hongsim {
namespace {

[[noreturn]] void reject(const std::string& name, double value, const std::string& range) {
  std::ostringstream msg;
  msg.precision(10);
  msg << "BatteryParams: " << name << " = " << value << " is out of range; allowed " << range;
  throw std::invalid_argument(msg.str());
}

std::string indexed(const char* name, std::size_t k) {
  return std::string(name) + "[" + std::to_string(k) + "]";
}

}  // namespace

void BatteryParams::set_ocv_table(const double* soc, std::size_t n_soc, const double* cell_v,
                                  std::size_t n_cell_v) {
  if (n_soc != n_cell_v) {
    throw std::invalid_argument("BatteryParams: ocv_soc has " + std::to_string(n_soc) +
                                " entries but ocv_cell_v has " + std::to_string(n_cell_v) +
                                "; the sizes must be equal");
  }
  if (n_soc > kBatteryOcvTableMax) {
    throw std::invalid_argument("BatteryParams: OCV table has " + std::to_string(n_soc) +
                                " points; allowed 2.." + std::to_string(kBatteryOcvTableMax));
  }
  ocv_count = n_soc;
  ocv_soc.fill(0.0);
  ocv_cell_v.fill(0.0);
  std::copy(soc, soc + n_soc, ocv_soc.begin());
  std::copy(cell_v, cell_v + n_soc, ocv_cell_v.begin());
}

void BatteryParams::validate() const {
  if (cells < 1) reject("cells", cells, "[1, inf)");
  if (!(capacity_ah > 0.0) || !std::isfinite(capacity_ah)) reject("capacity_ah", capacity_ah, "(0, inf)");
  if (!(internal_resistance_ohm >= 0.0) || !std::isfinite(internal_resistance_ohm)) {
    reject("internal_resistance_ohm", internal_resistance_ohm, "[0, inf)");
  }
  if (!(initial_soc >= 0.0 && initial_soc <= 1.0)) reject("initial_soc", initial_soc, "[0, 1]");
  if (ocv_count < 2 || ocv_count > kBatteryOcvTableMax) {
    reject("ocv_count", static_cast<double>(ocv_count),
           "[2, " + std::to_string(kBatteryOcvTableMax) + "]");
  }
  for (std::size_t k = 0; k < ocv_count; ++k) {
    if (!(ocv_soc[k] >= 0.0 && ocv_soc[k] <= 1.0) || (k > 0 && !(ocv_soc[k] > ocv_soc[k - 1]))) {
      reject(indexed("ocv_soc", k), ocv_soc[k],
             k == 0 ? std::string("[0, 1]")
                    : "(ocv_soc[k-1] = " + std::to_string(ocv_soc[k - 1]) +
                          ", 1] (strictly increasing)");
    }
    if (!(ocv_cell_v[k] > 0.0) || !std::isfinite(ocv_cell_v[k]) ||
        (k > 0 && !(ocv_cell_v[k] > ocv_cell_v[k - 1]))) {
      reject(indexed("ocv_cell_v", k), ocv_cell_v[k],
             k == 0 ? std::string("(0, inf)")
                    : "(ocv_cell_v[k-1] = " + std::to_string(ocv_cell_v[k - 1]) +
                          ", inf) (strictly increasing)");
    }
  }
}

BatteryState battery_initial_state(const BatteryParams& p) { return BatteryState{p.initial_soc, 0.0}; }

double battery_cell_ocv(const BatteryParams& p, double soc) {
  const std::size_t n = p.ocv_count;
  if (soc <= p.ocv_soc[0]) return p.ocv_cell_v[0];
  if (soc >= p.ocv_soc[n - 1]) return p.ocv_cell_v[n - 1];
  // Linear search: at most 16 points, cheaper and simpler than bisection here.
  std::size_t k = 1;
  while (soc > p.ocv_soc[k]) ++k;
  const double w = (soc - p.ocv_soc[k - 1]) / (p.ocv_soc[k] - p.ocv_soc[k - 1]);
  return p.ocv_cell_v[k - 1] + w * (p.ocv_cell_v[k] - p.ocv_cell_v[k - 1]);
}

double battery_terminal_voltage(const BatteryParams& p, const BatteryState& s, double current_a) {
  return p.cells * battery_cell_ocv(p, s.soc) - p.internal_resistance_ohm * current_a;
}

void battery_step(const BatteryParams& p, BatteryState& s, double current_a, double dt) {
  s.soc = std::clamp(s.soc - current_a * dt / (3600.0 * p.capacity_ah), 0.0, 1.0);
  s.current_a = current_a;
}

}  // namespace hongsim
