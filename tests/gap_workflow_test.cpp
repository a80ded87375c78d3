// End to end: the gap workflow on synthetic measured data (issue 12 §4, §5). The flagship case
// (a CEA ground take-off with the elevons' ground effect hidden, a nominal model without it) on
// a reduced library, and a null case (noise only). The full library and every entry are in
// `hongsim gap-eval` (docs/gap.md).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "gap/equation_error.h"
#include "gap/gap_eval.h"
#include "gap/gap_workflow.h"
#include "gap/synth.h"
#include "io/json_file.h"
#include "io/read_file.h"
#include "support/scratch_dir.h"

namespace hongsim::gap {
namespace {

using testing_support::ScratchDir;

const std::filesystem::path kRoot = HONGSIM_SOURCE_DIR;

std::filesystem::path synth(const std::filesystem::path& scenario, const EffectOverlay& truth, std::uint64_t seed,
                            const std::filesystem::path& out, const std::vector<std::string>& sets = {}) {
  SynthOptions o;
  o.scenario = scenario;
  o.truth_inline = truth;
  o.seed = seed;
  o.out_dir = out;
  o.sets = sets;
  o.quiet = true;
  return synthesize(o);
}

TEST(GapWorkflow, FlagshipTakeoffNamesTheElevonGroundEffectAndShrinksTheHeldOutGap) {
  const ScratchDir scratch("gap_flagship");
  const auto& dir = scratch.path;
  const auto scenario = kRoot / "scenarios" / "takeoff_att_cea_ground.yaml";
  const EffectOverlay truth = {{"elevon_ground_effect", {{"k", {0.85}}}}};
  GapOptions o;
  o.measured = synth(scenario, truth, 11, dir / "measured");
  o.holdout = synth(scenario, truth, 12, dir / "holdout");
  o.scenario = scenario;
  o.model_overlays = {kRoot / "gap" / "examples" / "no_elevon_ground_effect.yaml"};
  o.entries = {"elevon_ground_effect", "com_offset", "mass_error"};
  o.out_dir = dir / "gap";
  o.quiet = true;
  o.plots = false;
  o.selection.bootstrap = 50;
  const GapResult r = run_gap(o);
  ASSERT_EQ(r.verdict, "named");
  ASSERT_EQ(r.named.size(), 1u) << r.json["ranking"].dump();
  EXPECT_EQ(r.named[0].name, "elevon_ground_effect");
  EXPECT_NEAR(r.named[0].values[0], 0.85, 0.2 * 0.85);
  EXPECT_GE(r.shrink, 0.5);
  EXPECT_EQ(r.json["ranking"][0]["name"], "elevon_ground_effect");
  // The pitch residual is significant and grows near the ground: its growth peaks below 0.6 m
  // and has (almost) vanished in the highest fifth of the flight.
  bool pitch_localised = false;
  for (const auto& l : r.json["localisation"]) {
    if (l["channel"] != "pitch") continue;
    for (const auto& g : l["growth_regimes"]) {
      if (g["regime"].get<std::string>().rfind("height", 0) != 0) continue;
      const auto& bins = g["bins"];
      std::size_t peak = 0;
      for (std::size_t i = 0; i < bins.size(); ++i)
        if (bins[i]["growth_ms_over_mean"] > bins[peak]["growth_ms_over_mean"]) peak = i;
      EXPECT_LT(bins[peak]["to"].get<double>(), 0.6);
      EXPECT_LT(bins.back()["growth_ms_over_mean"].get<double>(), 0.3 * bins[peak]["growth_ms_over_mean"].get<double>());
      pitch_localised = true;
    }
  }
  EXPECT_TRUE(pitch_localised) << r.json["localisation"].dump();
  // Both comparisons are judged: every equation-error channel has a floor (a NaN contact window
  // in the record once switched all of them off without a word).
  for (const auto& c : equation_error_channels()) {
    bool judged = false;
    for (const auto& j : r.json["channels"]) judged = judged || j["name"] == c.name;
    EXPECT_TRUE(judged) << c.name;
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "gap" / "overlay.yaml"));
  EXPECT_TRUE(std::filesystem::exists(dir / "gap" / "report.md"));
}

TEST(GapWorkflow, NoiseOnlyGivesNoMissingEffect) {
  const ScratchDir scratch("gap_null");
  const auto& dir = scratch.path;
  const auto scenario = kRoot / "scenarios" / "gap" / "ident_hover_sea.yaml";
  const std::vector<std::string> sets = {"duration=4"};
  GapOptions o;
  o.measured = synth(scenario, {}, 21, dir / "measured", sets);
  o.scenario = scenario;
  o.sets = sets;
  o.entries = {"mass_error", "gyro_bias", "battery_resistance"};
  o.out_dir = dir / "gap";
  o.quiet = true;
  o.plots = false;
  o.selection.bootstrap = 50;
  const GapResult r = run_gap(o);
  EXPECT_EQ(r.verdict, "none") << r.json["statistics"].dump();
  EXPECT_TRUE(r.named.empty());
}

}  // namespace
}  // namespace hongsim::gap

namespace hongsim::gap {
namespace {

using testing_support::ScratchDir;

// The fast subset of gap-eval (issue 12 §5): one entry, one seed, a short log, and a library of
// four entries that all act in hover (the full library is `hongsim gap-eval`'s, docs/gap.md).
TEST(GapEval, FastSubsetNamesAHiddenPayloadFirst) {
  const ScratchDir scratch("gap_eval");
  const auto& dir = scratch.path;
  GapEvalOptions o;
  o.out_dir = dir;
  o.entries = {"mass_error"};
  o.library_entries = {"mass_error", "battery_resistance", "gyro_bias", "rotor_thrust_loss"};
  o.seeds = 1;
  o.null_cases = 0;
  o.pairs = false;
  o.out_of_library = false;
  o.sets = {"duration=4"};
  o.bootstrap = 50;
  o.quiet = true;
  const nlohmann::json j = run_gap_eval(o);
  ASSERT_EQ(j["errors"], 0) << j["cases"].dump();
  const auto& e = j["entries"]["mass_error"];
  EXPECT_EQ(e["cases"], 1);
  EXPECT_EQ(e["named_first_rate"], 1.0) << j["cases"].dump();
  EXPECT_EQ(e["parameter_ok_rate"], 1.0) << j["cases"].dump();
  EXPECT_GE(e["median_shrink"].get<double>(), 0.5);
  // Resumable: a second run reads the finished case instead of flying it again.
  const auto t0 = std::chrono::steady_clock::now();
  const nlohmann::json again = run_gap_eval(o);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_EQ(again["cases"], j["cases"]);
}

// The stand side of gap-eval: an encoder delay hidden in a stand log, named against its closest
// neighbour (an encoder offset turns the moment alike at one speed; only the protocol's two
// speeds tell them apart), plus a stand null case.
TEST(GapEval, FastStandSubsetNamesAHiddenEncoderDelayFirstAndANullNothing) {
  const ScratchDir scratch("gap_eval_stand");
  GapEvalOptions o;
  o.out_dir = scratch.path;
  o.entries = {"encoder_delay"};
  o.library_entries = {"encoder_delay", "encoder_offset"};
  o.seeds = 1;
  o.null_cases = 1;
  o.pairs = false;
  o.out_of_library = false;
  o.bootstrap = 50;
  o.quiet = true;
  const nlohmann::json j = run_gap_eval(o);
  ASSERT_EQ(j["errors"], 0) << j["cases"].dump();
  const auto& e = j["entries"]["encoder_delay"];
  EXPECT_EQ(e["named_first_rate"], 1.0) << j["cases"].dump();
  EXPECT_EQ(e["parameter_ok_rate"], 1.0) << j["cases"].dump();
  EXPECT_GE(e["median_shrink"].get<double>(), 0.5);
  for (const auto& c : j["cases"]) {
    if (c["id"] == "null_stand_1") {
      EXPECT_EQ(c["verdict"], "none") << c.dump();
    }
  }
}

// The summary of a campaign: a failed case is an error (not "still to run"), an entry the library
// marks not identifiable is reported with its reason and left out of the rates, and the rates
// are judged only once every identifiable entry has all its seeds.
// A summary over these entries' cases only (no nulls, pairs or out-of-library cases).
GapEvalOptions entries_summary(const std::filesystem::path& dir, std::vector<std::string> entries, int seeds) {
  GapEvalOptions o;
  o.out_dir = dir;
  o.entries = std::move(entries);
  o.seeds = seeds;
  o.null_cases = 0;
  o.pairs = false;
  o.out_of_library = false;
  o.summary_only = true;
  o.quiet = true;
  return o;
}

TEST(GapEval, SummaryCountsFailuresAndReportsEntriesThatAreNotIdentifiable) {
  const ScratchDir scratch("gap_eval_summary");
  GapEvalOptions o = entries_summary(scratch.path, {"mass_error", "servo_backlash"}, 2);
  auto write_case = [&](const std::string& id, const nlohmann::json& score) {
    std::filesystem::create_directories(scratch.path / "cases" / id);
    io::write_json(scratch.path / "cases" / id / "score.json", score);
  };
  const nlohmann::json named = {{"id", "mass_error_1"}, {"kind", "entry"}, {"hidden", {"mass_error"}},
                                {"named_first", true}, {"parameter_ok", true}, {"shrink", 0.9}, {"relative_error", 0.01},
                                {"model_noise", false}};
  write_case("mass_error_1", named);
  write_case("servo_backlash_1", {{"id", "servo_backlash_1"}, {"kind", "entry"}, {"error", "synth failed"}});
  nlohmann::json j = run_gap_eval(o);
  EXPECT_EQ(j["errors"], 1);
  EXPECT_EQ(j["pending"], 2);  // mass_error_2, servo_backlash_2
  EXPECT_FALSE(j["entries"]["servo_backlash"]["not_identifiable"].get<std::string>().empty());
  EXPECT_EQ(j["identifiable_entries"], 1);
  EXPECT_EQ(j["requirements"]["identifiable_entries_14"], false);
  EXPECT_TRUE(j["requirements"]["entries_named_first_90_and_parameter_90"].is_null()) << "mass_error has 1 of 2 seeds";
  nlohmann::json second = named;
  second["id"] = "mass_error_2";
  write_case("mass_error_2", second);
  j = run_gap_eval(o);
  EXPECT_EQ(j["requirements"]["entries_named_first_90_and_parameter_90"], true) << "servo_backlash is not counted";
  second["named_first"] = false;
  write_case("mass_error_2", second);
  j = run_gap_eval(o);
  EXPECT_EQ(j["requirements"]["entries_named_first_90_and_parameter_90"], false);
  EXPECT_NE(io::read_file(scratch.path / "gap_eval.md").find("Not identifiable (counted against the 14): `servo_backlash`"), std::string::npos);
}

TEST(GapEval, AFlightScoredWithTheOtherModelNoiseIsStillToRun) {
  const ScratchDir scratch("gap_eval_stale");
  GapEvalOptions o = entries_summary(scratch.path, {"mass_error", "esc_lag"}, 1);  // a flight and a stand entry
  auto write_case = [&](const std::string& id, const std::string& entry) {
    std::filesystem::create_directories(scratch.path / "cases" / id);
    // As scored before session 16: no "model_noise" (a noisy model).
    io::write_json(scratch.path / "cases" / id / "score.json",
                   {{"id", id}, {"kind", "entry"}, {"hidden", {entry}}, {"named_first", true}, {"parameter_ok", true},
                    {"shrink", 0.9}, {"relative_error", 0.01}});
  };
  write_case("mass_error_1", "mass_error");
  write_case("esc_lag_1", "esc_lag");
  nlohmann::json j = run_gap_eval(o);
  EXPECT_EQ(j["pending"], 1) << "the flight is to run again; the stand has no model noise to differ in";
  EXPECT_EQ(j["pending_rescored"], 1);
  EXPECT_TRUE(j["entries"].contains("esc_lag"));
  EXPECT_FALSE(j["entries"].contains("mass_error"));
  o.model_noise = true;
  j = run_gap_eval(o);
  EXPECT_EQ(j["pending"], 0);
  EXPECT_TRUE(j["entries"].contains("mass_error"));
}

}  // namespace
}  // namespace hongsim::gap
