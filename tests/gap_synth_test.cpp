// `hongsim synth` (src/gap/synth.h) on a 1 s hover: DIR/log.csv holds exactly the measured
// columns and passes the measured-log checks, DIR/truth/overlay.yaml holds the hidden truth,
// DIR/log.json (which the gap workflow may read) does not give the truth away, the hidden
// effect acts on the log, and the same seed writes the same bytes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "gap/measured_log.h"
#include "gap/measurement.h"
#include "gap/synth.h"
#include "io/flight_log.h"
#include "sim/model_overlay.h"
#include "support/scratch_dir.h"

namespace hongsim::gap {
namespace {

using testing_support::ScratchDir;
using testing_support::slurp;

const std::filesystem::path kScenario = std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "hover_sea.yaml";

SynthOptions options(const std::filesystem::path& out, const std::vector<std::filesystem::path>& truth,
                     std::uint64_t seed) {
  SynthOptions o;
  o.scenario = kScenario;
  o.sets = {"duration=1"};
  o.truth = truth;
  o.seed = seed;
  o.out_dir = out;
  o.quiet = true;
  return o;
}

double mean_of(const io::FlightLog& log, const std::string& c, double from_s) {
  double s = 0;
  int n = 0;
  for (std::size_t r = 0; r < log.rows(); ++r)
    if (log.column("t")[r] >= from_s) { s += log.column(c)[r]; ++n; }
  return s / n;
}

TEST(GapSynth, WritesTheMeasuredLogAndHidesTheTruth) {
  ScratchDir dir("gap_synth");
  const auto truth_file = dir.path / "truth_in.yaml";
  std::ofstream(truth_file) << "effects: {mass_error: {delta_kg: 0.2345678}}\n";
  const auto out = dir.path / "a";
  const std::filesystem::path log_csv = synthesize(options(out, {truth_file}, 5));
  EXPECT_EQ(log_csv, out / "log.csv");
  ASSERT_TRUE(std::filesystem::exists(out / "log.csv"));
  ASSERT_TRUE(std::filesystem::exists(out / "log.json"));
  ASSERT_TRUE(std::filesystem::exists(out / "truth" / "overlay.yaml"));

  // Exactly the measured columns, in order; a second of data that passes the reader's checks.
  const std::string csv = slurp(out / "log.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  std::string expected;
  for (const auto& c : measured_columns()) expected += (expected.empty() ? "" : ",") + c;
  EXPECT_EQ(header, expected);
  EXPECT_EQ(header.find("servo_pos"), std::string::npos);
  io::FlightLog log;
  ASSERT_NO_THROW(log = read_measured_log(out / "log.csv", 1.0));
  EXPECT_EQ(log.columns, measured_columns());
  EXPECT_GE(log.rows(), 190u);
  EXPECT_LE(log.rows(), 202u);

  // The truth is in the sidecar...
  const EffectOverlay truth = read_overlay_file(out / "truth" / "overlay.yaml");
  ASSERT_EQ(truth.size(), 1u);
  EXPECT_EQ(truth.at("mass_error").at("delta_kg"), std::vector<double>{0.2345678});
  // ...and not in what the workflow reads.
  const std::string side = slurp(out / "log.json");
  EXPECT_FALSE(side.empty());
  for (const char* secret : {"mass_error", "delta_kg", "0.2345678", "2345678", "truth_in"})
    EXPECT_EQ(side.find(secret), std::string::npos) << "log.json gives away '" << secret << "':\n" << side;
  EXPECT_EQ(csv.find("mass_error"), std::string::npos);
  // Nothing of the truth in DIR itself besides truth/ and the two log files.
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_TRUE(name == "log.csv" || name == "log.json" || name == "truth") << name;
  }

  // Same seed, same bytes; the hidden payload acts on the log (more thrust than the null case).
  const auto again = dir.path / "b";
  synthesize(options(again, {truth_file}, 5));
  EXPECT_TRUE(slurp(again / "log.csv") == csv) << "same seed, different log.csv";
  const auto null_case = dir.path / "null";
  synthesize(options(null_case, {}, 5));
  const io::FlightLog null_log = read_measured_log(null_case / "log.csv", 1.0);
  EXPECT_TRUE(read_overlay_file(null_case / "truth" / "overlay.yaml").empty());
  EXPECT_GT(mean_of(log, "thrust_cmd", 0.3), mean_of(null_log, "thrust_cmd", 0.3) + 0.01)
      << "a 0.23 kg payload on 2.25 kg should raise the hover thrust command";
  EXPECT_GT(mean_of(log, "battery_a", 0.3), mean_of(null_log, "battery_a", 0.3));
}

TEST(GapSynth, DifferentSeedsDifferentLogs) {
  ScratchDir dir("gap_synth_seeds");
  synthesize(options(dir.path / "s1", {}, 1));
  synthesize(options(dir.path / "s2", {}, 2));
  EXPECT_FALSE(slurp(dir.path / "s1" / "log.csv") == slurp(dir.path / "s2" / "log.csv"));
}

}  // namespace
}  // namespace hongsim::gap
