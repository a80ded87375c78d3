#include "gap/scan_plan.h"

#include <algorithm>
#include <cmath>

namespace hongsim::gap {

ScanPlan scan_plan(double lo, double hi, double baseline, int intervals) {
  std::vector<double> above, below;  // ordered outwards from the baseline
  for (int i = 0; i <= intervals; ++i) {
    const double v = lo + (hi - lo) * i / intervals;
    if (std::fabs(v - baseline) <= 0.05 * (hi - lo)) continue;
    (v > baseline ? above : below).push_back(v);
  }
  std::reverse(below.begin(), below.end());
  ScanPlan plan;
  for (const auto* side : {&below, &above})
    for (std::size_t j = 0; j < side->size(); ++j)
      (j + 1 == side->size() ? plan.ends : j == 0 ? plan.nearest : j % 2 == 0 ? plan.coarse : plan.fine).push_back((*side)[j]);
  return plan;
}

}  // namespace hongsim::gap
