#include "gap/scan_vertex.h"

#include <algorithm>
#include <cmath>

namespace hongsim::gap {

std::optional<double> scan_vertex(std::vector<ScanPoint> scan) {
  scan.erase(std::remove_if(scan.begin(), scan.end(), [](const ScanPoint& p) { return !std::isfinite(p.cost); }), scan.end());
  if (scan.size() < 3) return std::nullopt;
  std::sort(scan.begin(), scan.end(), [](const ScanPoint& a, const ScanPoint& b) { return a.value < b.value; });
  const auto best = std::min_element(scan.begin(), scan.end(), [](const ScanPoint& a, const ScanPoint& b) { return a.cost < b.cost; });
  const std::size_t i = std::clamp<std::size_t>(best - scan.begin(), 1, scan.size() - 2);
  const ScanPoint& a = scan[i - 1];
  const ScanPoint& b = scan[i];
  const ScanPoint& c = scan[i + 1];
  // Divided differences: cost ~ b.cost + d1 (x - b) + d2 (x - b)(x - ...), the curvature d2.
  const double d_ab = (b.cost - a.cost) / (b.value - a.value);
  const double d_bc = (c.cost - b.cost) / (c.value - b.value);
  const double d2 = (d_bc - d_ab) / (c.value - a.value);
  if (!(d2 > 0)) return std::nullopt;
  // Vertex of cost = a.cost + d_ab (x - a) + d2 (x - a)(x - b).
  const double x = 0.5 * (a.value + b.value) - d_ab / (2 * d2);
  return std::clamp(x, a.value, c.value);
}

}  // namespace hongsim::gap
