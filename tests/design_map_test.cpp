// hongsim stand --sensitivity (stand/design_map.h) on a small map: the bundled design's numbers
// are the stand's and the analytic model's, the sensitivities move the way the resonance says
// (a heavier bell or lighter blades bring the collective lag mode down towards 1/rev and gamma0
// up), the map's collective mode crosses 1/rev between the light and the heavy bell, and the
// outputs are written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "stand/design_map.h"
#include "support/scratch_dir.h"

namespace hongsim {
namespace {

const DesignVariation& variation(const DesignMap& m, const std::string& prefix) {
  for (const auto& v : m.variations)
    if (v.parameter.rfind(prefix, 0) == 0) return v;
  throw std::runtime_error("no variation " + prefix);
}

TEST(DesignMap, SensitivitiesFollowTheResonanceAndTheMapIsWritten) {
  DesignMapOptions o;
  o.quiet = true;
  o.bell_scales = {0.5, 1, 2};
  o.skews_deg = {30, 45, 60};
  const DesignMap m = run_design_map(o);
  EXPECT_NEAR(m.throttle, 0.56, 0.01);
  // The stand's hover K_a and gamma0 (stand_regression_test: 4.93 N m, 49.3 deg over its own sweep).
  EXPECT_NEAR(m.bundled.k_a_n_m, 4.93, 0.3);
  EXPECT_NEAR(m.bundled.gamma0_deg, 49.3, 3);
  EXPECT_NEAR(m.bundled.analytic_k_a_n_m, m.bundled.k_a_n_m, 0.15 * m.bundled.k_a_n_m);
  const DesignVariation& bell = variation(m, "bell inertia");
  EXPECT_LT(bell.at_high.collective_per_rev, m.bundled.collective_per_rev);
  EXPECT_GT(bell.at_high.gamma0_deg, m.bundled.gamma0_deg + 20);  // 20 % more bell: 109 deg (stand)
  EXPECT_LT(bell.at_low.gamma0_deg, m.bundled.gamma0_deg);
  const DesignVariation& mass = variation(m, "blade mass");
  EXPECT_GT(mass.at_high.collective_per_rev, m.bundled.collective_per_rev);
  EXPECT_LT(mass.at_high.k_a_n_m, m.bundled.k_a_n_m);
  const DesignVariation& stops = variation(m, "hinge stops");
  EXPECT_NEAR(stops.at_low.k_a_n_m, m.bundled.k_a_n_m, 0.01 * m.bundled.k_a_n_m);  // A <= 0.1 stays off them
  ASSERT_EQ(m.collective_per_rev.size(), 3u);
  EXPECT_GT(m.collective_per_rev[1][0], 1.0);  // skew 45, bell x0.5: above 1/rev
  EXPECT_LT(m.collective_per_rev[1][2], 1.0);  // bell x2: below
  EXPECT_NEAR(m.collective_per_rev[1][1], m.bundled.collective_per_rev, 1e-9);

  testing_support::ScratchDir dir("design_map");
  write_design_map(m, dir.path);
  for (const char* f : {"design_map.json", "design_map.md", "design_map_k_a.png", "design_map_gamma0.png", "design_map_lag_mode.png"})
    EXPECT_TRUE(std::filesystem::file_size(dir.path / f) > 0) << f;
}

}  // namespace
}  // namespace hongsim
