#pragma once
// What the cyclic moment depends on (issue 13 §3), for `hongsim stand --sensitivity`:
//   - the sensitivities of K_a, gamma0, the linear range and the thrust loss to each rotor
//     parameter (the blades' mass and its spread, bell and hub inertia, hinge offset, skew,
//     friction, damping, stops, the inflow model), each varied both ways about the bundled
//     design on the MuJoCo stand at the hover throttle, with the analytic model's K_a and gamma0
//     (stand/analytic_cyclic.h) beside them;
//   - a map of K_a, gamma0 and the collective lag mode over the hub-to-blade inertia ratio and the
//     hinge skew, from the analytic model (it agrees with the stand within 3 % and 4 deg where
//     both are linear), the bundled design marked.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stand/rotor_design.h"

namespace hongsim {

struct DesignOutputs {
  // The stand, every effect on: K_a the slope of |M| over A <= 0.1 (through the origin), gamma0
  // the circular mean over four phases at A = 0.05, the linear range the A where |M| / A has
  // fallen 10 % below its value at A = 0.02, the thrust change at A = 0.1 against A = 0.
  double k_a_n_m, gamma0_deg, linear_limit_a, thrust_change_at_a01;
  // The analytic model at the same throttle (no friction, no stops, linear).
  double analytic_k_a_n_m, analytic_gamma0_deg, collective_per_rev;
};

struct DesignVariation {
  std::string parameter, unit;
  double nominal, low, high;  // the parameter's value in the bundled design and both variants
  DesignOutputs at_low, at_high;
};

struct DesignMapOptions {
  std::filesystem::path model;                  // empty: the bundled test_stand.xml
  std::vector<std::filesystem::path> overlays;  // model overlays, in order
  double hover_thrust_n = 11.0;                 // the throttle is the bundled design's for this
  int threads = 2;
  bool quiet = false;
  // The map's axes: the bell's inertia as multiples of the bundled one (the ratio axis follows
  // from it) and the skew.
  std::vector<double> bell_scales, skews_deg;
};

struct DesignMap {
  double throttle;
  DesignOutputs bundled;
  std::vector<DesignVariation> variations;
  // Map rows are skews, columns bell scales. Ratio: (hub + bell inertia) / (the two blades'
  // inertia about the shaft).
  std::vector<double> bell_scales, inertia_ratio, skews_deg;
  std::vector<std::vector<double>> k_a, gamma0_deg, collective_per_rev;
  double bundled_ratio, bundled_skew_deg;
};

DesignMap run_design_map(const DesignMapOptions& options);
nlohmann::json design_map_json(const DesignMap& map);
// design_map.json, design_map.md and the PNG maps into `dir` (atomically each).
void write_design_map(const DesignMap& map, const std::filesystem::path& dir);

}  // namespace hongsim
