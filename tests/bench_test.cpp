// `hongsim bench` machinery on a few hundred steps: every model and mode runs, the held
// Hong He hovers (thrust near its weight share, contacts gated off), and bench.json carries
// the fields issue 2 asks for.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "bench/bench.h"
#include "io/json_file.h"

namespace hongsim {
namespace {

// bench.json as write_bench_json writes it, read back.
nlohmann::json written_json(const std::vector<BenchResult>& results, const BenchOptions& o) {
  const auto dir = std::filesystem::temp_directory_path() / ("hongsim_bench_test_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  write_bench_json(results, o, dir / "bench.json");
  const nlohmann::json j = io::read_json(dir / "bench.json");
  std::filesystem::remove_all(dir);
  return j;
}

TEST(Bench, ShortRunWritesTheIssueFields) {
  BenchOptions o;
  o.models = {"stand", "hong_he"};
  o.steps = 300;
  o.settle_s = 0.05;
  o.quiet = true;
  const std::vector<BenchResult> results = run_bench(o);
  ASSERT_EQ(results.size(), 2u);
  for (const BenchResult& r : results) {
    EXPECT_EQ(r.effects.steps, 300) << r.name;
    EXPECT_EQ(r.effects_off.steps, 300) << r.name;
    EXPECT_EQ(r.bare.steps, 300) << r.name;
    EXPECT_GT(r.effects.rtf(), 0) << r.name;
    EXPECT_GT(r.overhead_ratio(), 0) << r.name;
    EXPECT_GT(r.peak_rss_mb, 1) << r.name;
    EXPECT_DOUBLE_EQ(r.dt, 1e-4) << r.name;
  }
  const BenchResult& hh = results[1];
  EXPECT_EQ(hh.name, "hong_he");
  EXPECT_EQ(hh.collision_skipped_fraction, 1.0);  // held 1 m up: nothing can touch
  ASSERT_EQ(hh.rotor_thrust_n.size(), 2u);
  for (double t : hh.rotor_thrust_n) EXPECT_NEAR(t, 11.0, 2.0);  // spinning at ~hover

  const nlohmann::json j = written_json(results, o);
  ASSERT_EQ(j["models"].size(), 2u);
  for (const auto& m : j["models"]) {
    for (const char* key : {"name", "dt", "steps_per_s", "rtf", "bare_rtf", "overhead_ratio", "peak_rss_mb"})
      EXPECT_TRUE(m.contains(key)) << key;
    for (const char* key : {"ngeom", "nv", "nefc"}) EXPECT_TRUE(m["notes"].contains(key)) << key;
  }
  EXPECT_EQ(j["models"][1]["notes"]["nefc"], 10);  // weld (6) + blade-hinge friction loss (4)
}

// The closed-loop figure of eight: flown by FlightRig, timed once on the path; the reference
// modes replay 0.2 s stretches (3000 steps = one and a half of them) of free flight.
TEST(Bench, FigureEightIsFlownClosedLoop) {
  BenchOptions o;
  o.models = {"figure8_sea"};
  o.steps = 3000;
  o.quiet = true;
  const std::vector<BenchResult> results = run_bench(o);
  ASSERT_EQ(results.size(), 1u);
  const BenchResult& r = results[0];
  EXPECT_EQ(r.name, "figure8_sea");
  for (const BenchModeResult* mr : {&r.effects, &r.effects_off, &r.bare}) EXPECT_EQ(mr->steps, 3000);
  EXPECT_EQ(r.nefc, 4);  // free flight: the blade-hinge friction loss only
  ASSERT_EQ(r.rotor_thrust_n.size(), 2u);
  for (double t : r.rotor_thrust_n) EXPECT_NEAR(t, 11.0, 4.0);  // flying, not falling
  EXPECT_GT(r.overhead_ratio(), 0);
}

// The reduced rotor's row is timed in the same run as the blade-resolved one and measured
// against it (issue 15 §3).
TEST(Bench, QuasiSteadyRowIsMeasuredAgainstTheBladeResolvedOne) {
  BenchOptions o;
  o.models = {"figure8_sea", "figure8_sea_quasi_steady"};
  o.steps = 400;
  o.quiet = true;
  const std::vector<BenchResult> results = run_bench(o);
  ASSERT_EQ(results.size(), 2u);
  const BenchResult& q = results[1];
  EXPECT_EQ(q.name, "figure8_sea_quasi_steady");
  EXPECT_DOUBLE_EQ(q.dt, 1e-3);
  EXPECT_EQ(q.nbody, results[0].nbody - 4);  // no blades
  for (double t : q.rotor_thrust_n) EXPECT_NEAR(t, 11.0, 4.0);  // flying
  const nlohmann::json j = written_json(results, o);
  const nlohmann::json& targets = j["models"][1]["targets"];
  EXPECT_EQ(targets["against"], "figure8_sea");
  EXPECT_GT(targets["rtf_ratio"].get<double>(), 1.0);  // measured 5.7
  EXPECT_EQ(targets["rtf_ratio_min"], 30.0);
}

TEST(Bench, UnknownModelIsRejected) {
  BenchOptions o;
  o.models = {"stand", "boat"};
  o.steps = 10;
  o.quiet = true;
  EXPECT_THROW(run_bench(o), std::runtime_error);
}

}  // namespace
}  // namespace hongsim
