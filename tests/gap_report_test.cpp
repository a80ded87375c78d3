// report.md from gap.json: every shape of gap.json the workflow writes renders.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gap/gap_report.h"

namespace hongsim::gap {
namespace {

// The smallest gap.json of a "none" verdict, as run_gap writes it.
nlohmann::json minimal_gap_json() {
  return {{"verdict", "none"},
          {"named_effects", nlohmann::json::array()},
          {"shrink", 0.0},
          {"statistics", {{"p_before", 0.4}, {"ms_over_floor_before", 1.01}, {"ms_over_floor_after_fit", 1.01},
                          {"p_after_fit", 0.4}, {"effective_samples", 900.0}, {"effective_channels", 12.0}}},
          {"inputs", {{"measured", "log.csv"}, {"scenario", "s.yaml"}}},
          {"holdout", "last 30 %"},
          {"wall_s", 1.0},
          {"replays", 4},
          {"overlay", "overlay.yaml"},
          {"channels", nlohmann::json::array()},
          {"localisation", nlohmann::json::array()},
          {"ranking", nlohmann::json::array()},
          {"separating_experiments", nlohmann::json::array()},
          {"gap_excess_before", 0.0},
          {"gap_excess_after", 0.0},
          {"gap_before", nlohmann::json::object()},
          {"gap_after", nlohmann::json::object()},
          {"metrics", {{"measured", {{"pitch_err_max_deg", 3.0}}}, {"before", {{"pitch_err_max_deg", 2.5}}},
                       {"after", {{"pitch_err_max_deg", 2.9}}}}}};
}

std::string render(const nlohmann::json& j) {
  const auto dir = std::filesystem::temp_directory_path() / "hongsim_gap_report_test";
  std::filesystem::create_directories(dir);
  ReportInputs in;
  in.out_dir = dir;
  in.json = j;
  in.plots = false;
  write_gap_report(in);
  std::ifstream f(dir / "report.md");
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(GapReport, MetricsOfBothModelsAreTabulated) {
  const std::string md = render(minimal_gap_json());
  EXPECT_NE(md.find("No missing effect found"), std::string::npos);
  EXPECT_NE(md.find("| pitch_err_max_deg | 3 | 2.5 | 2.9 |"), std::string::npos) << md;
}

// Equation error alone re-flies nothing, so the models have no metrics (session 10: reading the
// missing keys of a const json threw "type must be number" after the whole analysis had run).
TEST(GapReport, ModelsWithoutMetricsShowADash) {
  nlohmann::json j = minimal_gap_json();
  j["metrics"]["before"] = nlohmann::json::object();
  j["metrics"]["after"] = nlohmann::json::object();
  const std::string md = render(j);
  EXPECT_NE(md.find("| pitch_err_max_deg | 3 | - | - |"), std::string::npos) << md;
}

}  // namespace
}  // namespace hongsim::gap
