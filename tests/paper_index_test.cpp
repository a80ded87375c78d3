// scenarios/paper.yaml, the index `hongsim paper` runs: every scenario it names exists, every
// required outcome of issue 3 is declared (so the report's table cannot silently drop one), and
// a malformed index fails with the file, line and key.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "experiments/paper_suite.h"
#include "support/scratch_dir.h"

namespace hongsim {
namespace {

const std::filesystem::path kIndex = std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "paper.yaml";

TEST(PaperIndex, NamesExistingScenariosAndDeclaresEveryRequiredOutcomeOfTheIssue) {
  const auto comparisons = read_paper_index(kIndex);
  std::map<std::string, PaperComparison> by_id;
  for (const auto& c : comparisons) {
    for (const auto& f : {c.sea, c.cea, c.reference}) {
      if (!f.empty()) {
        EXPECT_TRUE(std::filesystem::exists(f)) << c.id << ": " << f;
      }
    }
    by_id[c.id] = c;
  }
  auto get = [&](const std::string& id) {
    EXPECT_TRUE(by_id.count(id)) << id;
    return by_id[id];
  };
  // Attitude take-off: CEA on the ground >= 2.5x SEA and >= 2.5x CEA on the pedestal.
  EXPECT_EQ(get("takeoff_att.pitch_err_max_deg").cea_over_sea_min, 2.5);
  const PaperComparison pedestal = get("takeoff_att.pitch_err_max_deg_cea_pedestal");
  EXPECT_EQ(pedestal.reference.filename(), "takeoff_att_cea_ground.yaml");
  EXPECT_EQ(pedestal.reference_over_cea_min, 2.5);
  // Position take-off: SEA <= 15 % of CEA.
  EXPECT_EQ(get("takeoff_pos.x_err_max_m").sea_over_cea_max, 0.15);
  // Figure of eight and both wind steps: SEA's yaw errors lower.
  for (const char* id : {"figure8.yaw_err_median_deg", "figure8.yaw_err_max_deg", "wind_step_x.yaw_err_max_deg",
                         "wind_step_y.yaw_err_max_deg"}) {
    EXPECT_TRUE(get(id).required_direction) << id;
    EXPECT_EQ(get(id).better, "sea_lower") << id;
  }
  // Transition: -65 deg with <= 2 deg overshoot, >= 9 m/s.
  EXPECT_EQ(get("transition.pitch_min_deg").sea_min, -67.0);
  EXPECT_EQ(get("transition.speed_max_m_s").sea_min, 9.0);
}

TEST(PaperIndex, MalformedEntriesFailNamingTheComparison) {
  testing_support::ScratchDir dir("paper_index");
  auto index_with = [&](const std::string& extra) {
    const auto f = dir.path / "paper.yaml";
    std::ofstream(f) << "comparisons:\n  - {id: a.b, metric: m, sea: s.yaml, better: sea_lower" << extra << "}\n";
    return f;
  };
  EXPECT_THROW(
      {
        try {
          read_paper_index(index_with(", required_directoin: true"));
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find("paper.yaml:2: comparison a.b: unknown key 'required_directoin'"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      std::runtime_error);
  EXPECT_THROW(read_paper_index(index_with(", reference: r.yaml")), std::runtime_error);
  EXPECT_THROW(read_paper_index(index_with(", reference_over_cea_min: 2")), std::runtime_error);
  EXPECT_NO_THROW(read_paper_index(index_with(", reference: r.yaml, reference_over_cea_min: 2")));
  EXPECT_THROW(read_paper_index(index_with(", agree_within: 0.15")), std::runtime_error);  // against what?
  EXPECT_NO_THROW(read_paper_index(index_with(", agree_within: 0.15, paper_sea: 9")));
}

}  // namespace
}  // namespace hongsim
