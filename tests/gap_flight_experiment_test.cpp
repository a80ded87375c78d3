// The flight experiment's model runs (src/gap/flight_experiment.h): a noisy model re-flies the
// scenario with the replays' seed, so two seeds fly two flights; a model without noise flies
// the one flight the commands make, whatever the seed, and a parameter (a constant gyro
// offset) still reaches it.
#include <gtest/gtest.h>

#include <filesystem>

#include "gap/flight_experiment.h"
#include "support/scratch_dir.h"

namespace hongsim::gap {
namespace {

using testing_support::ScratchDir;

const std::filesystem::path kRoot = HONGSIM_SOURCE_DIR;

Scenario short_hover() { return load_scenario(kRoot / "scenarios" / "gap" / "ident_hover_sea.yaml", {"duration=1"}); }

bool same_log(const io::FlightLog& a, const io::FlightLog& b) { return a.columns == b.columns && a.data == b.data; }

TEST(GapFlightExperiment, ANoisyModelFliesAnotherFlightPerSeed) {
  const ScratchDir scratch("gap_flight_noisy");
  const FlightExperiment ex(short_hover(), FlightComparison::output, true);
  const auto a = ex.run_model({}, 1, scratch.path / "a");
  const auto b = ex.run_model({}, 2, scratch.path / "b");
  ASSERT_GT(a.log.rows(), 100u);
  EXPECT_FALSE(same_log(a.log, b.log));
}

TEST(GapFlightExperiment, AModelWithoutNoiseFliesOneFlightWhateverTheSeed) {
  const ScratchDir scratch("gap_flight_quiet");
  const FlightExperiment ex(short_hover(), FlightComparison::output, false);
  const auto a = ex.run_model({}, 1, scratch.path / "a");
  const auto b = ex.run_model({}, 2, scratch.path / "b");
  ASSERT_GT(a.log.rows(), 100u);
  EXPECT_TRUE(same_log(a.log, b.log));
  const auto offset = ex.run_model({{"imu", {{"gyro_bias_rad_s", {0.0, 0.0, 0.02}}}}}, 1, scratch.path / "c");
  EXPECT_FALSE(same_log(a.log, offset.log));
}

}  // namespace
}  // namespace hongsim::gap
