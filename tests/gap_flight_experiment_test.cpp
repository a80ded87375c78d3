// The flight experiment's model runs (src/gap/flight_experiment.h): a noisy model re-flies the
// scenario with the replays' seed, so two seeds fly two flights; a model without noise flies
// the one flight the commands make, whatever the seed, and a parameter (a constant gyro
// offset) still reaches it. Re-flight and equation error on two threads give the channels of
// the two done one after the other, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "gap/flight_experiment.h"
#include "support/scratch_dir.h"

namespace hongsim::gap {
namespace {

using testing_support::ScratchDir;

const std::filesystem::path kRoot = HONGSIM_SOURCE_DIR;

Scenario short_hover() { return load_scenario(kRoot / "scenarios" / "gap" / "ident_hover_sea.yaml", {"duration=1"}); }

bool same_log(const io::FlightLog& a, const io::FlightLog& b) { return a.columns == b.columns && a.data == b.data; }

// The model's flights from seeds 1 and 2 (and the experiment, for more).
struct TwoSeeds {
  FlightExperiment ex;
  io::FlightLog a, b;
};
TwoSeeds fly_two_seeds(bool model_noise, const std::filesystem::path& dir) {
  FlightExperiment ex(short_hover(), FlightComparison::output, model_noise);
  io::FlightLog a = ex.run_model({}, 1, dir / "a").log, b = ex.run_model({}, 2, dir / "b").log;
  EXPECT_GT(a.rows(), 100u);
  return {std::move(ex), std::move(a), std::move(b)};
}

TEST(GapFlightExperiment, ANoisyModelFliesAnotherFlightPerSeed) {
  const ScratchDir scratch("gap_flight_noisy");
  const TwoSeeds f = fly_two_seeds(true, scratch.path);
  EXPECT_FALSE(same_log(f.a, f.b));
}

TEST(GapFlightExperiment, AModelWithoutNoiseFliesOneFlightWhateverTheSeed) {
  const ScratchDir scratch("gap_flight_quiet");
  const TwoSeeds f = fly_two_seeds(false, scratch.path);
  EXPECT_TRUE(same_log(f.a, f.b));
  const auto offset = f.ex.run_model({{"imu", {{"gyro_bias_rad_s", {0.0, 0.0, 0.02}}}}}, 1, scratch.path / "c");
  EXPECT_FALSE(same_log(f.a, offset.log));
}

TEST(GapFlightExperiment, TheReFlightAndTheEquationErrorOnTwoThreadsGiveTheSameChannels) {
  const ScratchDir scratch("gap_flight_two_threads");
  const FlightExperiment ex(short_hover(), FlightComparison::both);
  const io::FlightLog record = ex.simulate({}, 3, scratch.path / "record");
  const std::vector<double> grid = ex.grid(record, 50.0);
  const EffectOverlay extra = {{"imu", {{"gyro_bias_rad_s", {0.0, 0.0, 0.02}}}}};
  Experiment::ModelRun one, two;
  const Eigen::MatrixXd a = ex.run_and_read(extra, 1, scratch.path / "one", record, grid, 1, one);
  const Eigen::MatrixXd b = ex.run_and_read(extra, 1, scratch.path / "two", record, grid, 2, two);
  ASSERT_EQ(a.cols(), static_cast<Eigen::Index>(ex.channels().size()));
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  int finite = 0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double x = a.data()[i], y = b.data()[i];
    EXPECT_TRUE(x == y || (std::isnan(x) && std::isnan(y))) << i;
    finite += std::isfinite(x);
  }
  EXPECT_GT(finite, a.size() / 2);
  EXPECT_TRUE(same_log(one.log, two.log));
}

}  // namespace
}  // namespace hongsim::gap
