// The passes of a scalar entry's scan (src/gap/scan_plan.h): together they are the whole evenly
// spaced scan less the baseline's point; the first pass is the end on each side of the baseline
// (a threshold or a saturation far out); the next the point nearest to it on each side (the local
// slope); the ends, the nearest points and the coarse pass leave out at most every second point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gap/scan_plan.h"

namespace hongsim::gap {
namespace {

std::vector<double> sorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(ScanPlan, ABaselineAtTheLowEndIsScannedAtTheEndThenAtItsNearestPointAndEveryOtherPoint) {
  const ScanPlan p = scan_plan(0.0, 1.0, 0.0, 5);
  EXPECT_EQ(p.ends, (std::vector<double>{1.0}));
  EXPECT_EQ(p.nearest, (std::vector<double>{0.2}));
  EXPECT_EQ(p.coarse, (std::vector<double>{0.6}));
  EXPECT_EQ(sorted(p.fine), (std::vector<double>{0.4, 0.8}));
}

TEST(ScanPlan, ABaselineInsideTheRangeIsScannedOnBothSides) {
  const ScanPlan p = scan_plan(-8.0, 8.0, 0.0, 5);  // points -8, -4.8, -1.6, 1.6, 4.8, 8
  auto near = [](std::vector<double> v, std::vector<double> want) {
    v = sorted(v);
    if (v.size() != want.size()) return false;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (std::fabs(v[i] - want[i]) > 1e-12) return false;
    return true;
  };
  EXPECT_TRUE(near(p.ends, {-8, 8}));
  EXPECT_TRUE(near(p.nearest, {-1.6, 1.6}));
  EXPECT_TRUE(p.coarse.empty());
  EXPECT_TRUE(near(p.fine, {-4.8, 4.8}));
}

TEST(ScanPlan, ThePassesAreTheWholeScanLessTheBaselinesPoint) {
  for (double baseline : {0.0, 0.13, 0.4, 0.5, 0.77, 1.0})
    for (int intervals : {1, 2, 3, 5, 8}) {
      const ScanPlan p = scan_plan(0.0, 1.0, baseline, intervals);
      std::vector<double> both = p.ends;
      both.insert(both.end(), p.nearest.begin(), p.nearest.end());
      both.insert(both.end(), p.coarse.begin(), p.coarse.end());
      both.insert(both.end(), p.fine.begin(), p.fine.end());
      std::vector<double> whole;
      for (int i = 0; i <= intervals; ++i) {
        const double v = static_cast<double>(i) / intervals;
        if (std::fabs(v - baseline) > 0.05) whole.push_back(v);
      }
      EXPECT_EQ(sorted(both), whole) << baseline << " " << intervals;
      EXPECT_LE(p.fine.size(), p.ends.size() + p.nearest.size() + p.coarse.size()) << baseline << " " << intervals;
      EXPECT_LE(p.nearest.size(), p.ends.size()) << baseline << " " << intervals;  // one per side at most
      // The ends of the range come first, unless one is the baseline.
      for (double end : {0.0, 1.0}) {
        if (std::fabs(end - baseline) <= 0.05) continue;
        EXPECT_NE(std::find(p.ends.begin(), p.ends.end(), end), p.ends.end()) << baseline << " " << intervals;
      }
    }
}

}  // namespace
}  // namespace hongsim::gap
