// Where a scanned entry's fit starts (src/gap/scan_vertex.h): the vertex of a parabola through
// the scan's best point and its neighbours. A quadratic cost gives its own minimum exactly,
// wherever the scan's points fall and in whatever order they come; the best point at an end
// of the scan uses the two nearest points; a concave or flat triple gives no vertex; the
// vertex never leaves the three points' span; the canard scan that misled a fit gives a
// start next to its best point.
#include <gtest/gtest.h>

#include <cmath>

#include "gap/scan_vertex.h"

namespace hongsim::gap {
namespace {

std::vector<ScanPoint> quadratic_scan(double x_min, const std::vector<double>& xs) {
  std::vector<ScanPoint> s;
  for (double x : xs) s.push_back({x, 1.0 + 3.0 * (x - x_min) * (x - x_min)});
  return s;
}

TEST(ScanVertex, AQuadraticCostGivesItsMinimumWhereverTheScanFalls) {
  const std::vector<double> xs{0.3, -0.5, 0.1, -0.1, 0.5, -0.3};  // unsorted on purpose
  for (double x_min : {-0.47, -0.35, -0.2, 0.0, 0.12, 0.38}) {
    const auto v = scan_vertex(quadratic_scan(x_min, xs));
    ASSERT_TRUE(v.has_value()) << x_min;
    EXPECT_NEAR(*v, x_min, 1e-12) << x_min;
  }
}

TEST(ScanVertex, UnevenSpacingAndNonFinitePointsAreHandled) {
  auto s = quadratic_scan(0.27, {0.0, 0.2, 0.25, 0.6, 1.0});
  s.push_back({0.4, NAN});  // a replay that failed
  const auto v = scan_vertex(s);
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR(*v, 0.27, 1e-12);
}

TEST(ScanVertex, TheVertexStaysInsideTheThreePoints) {
  // Best at the scan's end, the minimum beyond it: the vertex is clamped to the end.
  const auto v = scan_vertex(quadratic_scan(1.4, {0.0, 0.2, 0.4, 0.6, 0.8, 1.0}));
  ASSERT_TRUE(v.has_value());
  EXPECT_DOUBLE_EQ(*v, 1.0);
}

TEST(ScanVertex, NoVertexWithoutCurvatureOrPoints) {
  EXPECT_FALSE(scan_vertex({{0, 1}, {1, 2}}).has_value());
  EXPECT_FALSE(scan_vertex({{0, 1}, {1, 1}, {2, 1}}).has_value());          // flat
  EXPECT_FALSE(scan_vertex({{0, 1}, {1, 3}, {2, 4}, {3, 4.5}}).has_value()); // concave at the best end
}

TEST(ScanVertex, TheCanardScanStartsNextToItsBestPoint) {
  // canard_incidence_3 (session 15): nominal 1.74x the floor, truth -0.35 deg.
  const auto v = scan_vertex({{-0.5, 1.55}, {-0.3, 1.28}, {-0.1, 1.56}, {0.0, 1.74}, {0.1, 2.2}, {0.3, 3.1}, {0.5, 4.3}});
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR(*v, -0.3, 0.01);
}

}  // namespace
}  // namespace hongsim::gap
