// Equation error along the measured trajectory (gap/equation_error.h) on short synthetic logs of
// the SEA identification hover (4 s, the IMU columns as the flight software read them): the
// nominal model explains its own log, a payload shows as the analytic specific-force deficit, a
// gyro offset as a plain rate offset, and an encoder delay (which output error could not name)
// as an angular-acceleration residual that the same delay in the model removes.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>

#include "gap/channels.h"
#include "gap/equation_error.h"
#include "gap/measured_log.h"
#include "gap/synth.h"
#include "sim/flight_rig.h"
#include "support/scratch_dir.h"

namespace hongsim::gap {
namespace {

using testing_support::ScratchDir;

const std::filesystem::path kRoot = HONGSIM_SOURCE_DIR;
const std::filesystem::path kScenario = kRoot / "scenarios" / "gap" / "ident_hover_sea.yaml";
const std::vector<std::string> kSets = {"duration=4"};

enum Channel { kAccX, kAccY, kAccZ, kAlphaX, kAlphaY, kAlphaZ, kGyroX, kGyroY, kGyroZ };

// The measured logs, flown once for the whole suite.
class GapEquationError : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new ScratchDir("gap_equation_error");
    scenario_ = new Scenario(load_scenario(kScenario, kSets));
    logs_ = new std::map<std::string, io::FlightLog>;
    nominal_residuals_ = new std::map<std::string, Eigen::MatrixXd>;
    const std::map<std::string, EffectOverlay> truths = {
        {"null", {}},
        {"mass", {{"mass_error", {{"delta_kg", {0.2}}}}}},
        {"gyro", {{"imu", {{"gyro_bias_rad_s", {0.02, 0, 0}}}}}},
        {"encoder", {{"encoder", {{"filter_delay_s", {0.001}}}}}}};
    for (const auto& [name, truth] : truths) {
      SynthOptions o;
      o.scenario = kScenario;
      o.sets = kSets;
      o.truth_inline = truth;
      o.seed = 7;
      o.out_dir = scratch_->path / name;
      o.noise.imu_readings = true;
      o.quiet = true;
      (*logs_)[name] = read_measured_log(synthesize(o), 4.0);
    }
  }
  static void TearDownTestSuite() {
    delete nominal_residuals_;
    delete logs_;
    delete scenario_;
    delete scratch_;
  }

  static const io::FlightLog& log(const std::string& name) { return logs_->at(name); }
  static std::vector<double> grid(const std::string& name) { return comparison_grid(log(name), 0.0, 200); }
  // measured - model; the nominal model's residual is computed once per log.
  static Eigen::MatrixXd residual(const std::string& data, const EffectOverlay& extra = {}) {
    const bool nominal = extra.empty();
    if (nominal && nominal_residuals_->count(data)) return nominal_residuals_->at(data);
    const auto g = grid(data);
    Eigen::MatrixXd r = equation_error_measured(log(data), g) - equation_error_model(*scenario_, extra, log(data), g, 1);
    if (nominal) (*nominal_residuals_)[data] = r;
    return r;
  }

  static ScratchDir* scratch_;
  static Scenario* scenario_;
  static std::map<std::string, io::FlightLog>* logs_;
  static std::map<std::string, Eigen::MatrixXd>* nominal_residuals_;
};
ScratchDir* GapEquationError::scratch_ = nullptr;
Scenario* GapEquationError::scenario_ = nullptr;
std::map<std::string, io::FlightLog>* GapEquationError::logs_ = nullptr;
std::map<std::string, Eigen::MatrixXd>* GapEquationError::nominal_residuals_ = nullptr;

// Over the rows where the residual is defined.
struct Stats {
  double mean = 0, rms = 0;
  long n = 0;
};
Stats stats(const Eigen::MatrixXd& y, int c) {
  Stats s;
  for (Eigen::Index r = 0; r < y.rows(); ++r) {
    if (!std::isfinite(y(r, c))) continue;
    s.mean += y(r, c);
    s.rms += y(r, c) * y(r, c);
    ++s.n;
  }
  if (s.n) {
    s.mean /= s.n;
    s.rms = std::sqrt(s.rms / s.n);
  }
  return s;
}
// Standard deviation of the measured signal (its own variation).
double spread(const Eigen::MatrixXd& y, int c) {
  const Stats s = stats(y, c);
  return std::sqrt(std::max(0.0, s.rms * s.rms - s.mean * s.mean));
}

// Numbers seen on this build (seed 7, 782 rows), residual rms vs the measured channel's std:
//   eq_acc     x 0.050 vs 0.30, y 0.067 vs 0.068 (no signal in hover), z 0.089 vs 0.24 m/s^2;
//              means +0.008 -0.009 +0.029 (the accelerometer's turn-on bias, sigma 0.02).
//   eq_alpha   x 0.33 vs 0.54, y 0.86 vs 5.7, z 0.29 vs 0.45 rad/s^2; means < 0.035. The floor
//              is the gyro's white noise differenced over w (6.3e-3 rad/s * sqrt 2 / 0.04 s =
//              0.22) plus the once-per-rev vibration the log's samples alias.
//   eq_gyro    0.027 / 0.022 / 0.026 rad/s (the mocap rate: 0.1 deg over a +-50 ms fit, ~0.016,
//              plus the gyro's noise); means < 5e-4 (the EKF has removed the turn-on bias).
// Tolerances: about twice those levels; the channels that carry a signal (acc x, z; alpha y)
// also have to be explained to half their spread.
TEST_F(GapEquationError, NominalModelExplainsItsOwnLog) {
  const auto g = grid("null");
  const Eigen::MatrixXd measured = equation_error_measured(log("null"), g);
  const Eigen::MatrixXd r = residual("null");
  const auto& ch = equation_error_channels();
  ASSERT_EQ(ch.size(), 9u);
  const double rms_tol[9] = {0.12, 0.12, 0.16, 0.75, 2.0, 0.75, 0.05, 0.05, 0.05};
  const double mean_tol[9] = {0.06, 0.06, 0.06, 0.1, 0.1, 0.1, 0.005, 0.005, 0.005};
  for (int c = 0; c < 9; ++c) {
    const Stats sr = stats(r, c);
    std::printf("%-11s residual mean %+.4g rms %.4g | measured mean %+.4g std %.4g | n %ld\n",
                ch[c].name.c_str(), sr.mean, sr.rms, stats(measured, c).mean, spread(measured, c), sr.n);
    // Everything after the pre-roll's settling and inside the log is compared.
    EXPECT_GT(sr.n, static_cast<long>(0.95 * (g.size() - 2 * 8 - 10))) << ch[c].name;
    EXPECT_LT(sr.rms, rms_tol[c]) << ch[c].name;
    EXPECT_LT(std::fabs(sr.mean), mean_tol[c]) << ch[c].name;
  }
  for (int c : {kAccX, kAccZ, kAlphaY}) EXPECT_LT(stats(r, c).rms, 0.5 * spread(measured, c)) << ch[c].name;
  // The first window the model can fill starts after the pre-roll's settling.
  EXPECT_TRUE(std::isnan(r(0, kAccZ)));
}

// A payload delta_m at the centre of mass, unknown to the model: along the thrust axis (-z_B)
// the model's specific force is T/m, the aircraft's T/(m + dm), so eq_acc_z = -(measured along
// -z) dm / m. Tolerance: the null mean's (0.06).
TEST_F(GapEquationError, MassErrorGivesTheAnalyticSpecificForceDeficit) {
  const double dm = 0.2;
  const auto g = grid("mass");
  const Eigen::MatrixXd measured = equation_error_measured(log("mass"), g);
  const Eigen::MatrixXd r = residual("mass");
  ModelPtr model = scenario_model(*scenario_);
  const double m = model->body_subtreemass[mj_name2id(model.get(), mjOBJ_BODY, "airframe")];
  const double expected = -stats(measured, kAccZ).mean * dm / m;
  std::printf("mass %.4f kg + %.1f: eq_acc_z residual mean %+.4f, analytic %+.4f\n", m, dm, stats(r, kAccZ).mean,
              expected);
  EXPECT_NEAR(stats(r, kAccZ).mean, expected, 0.06);
  EXPECT_LT(std::fabs(stats(r, kAccX).mean), 0.06);
  EXPECT_LT(std::fabs(stats(r, kAccY).mean), 0.06);
}

// The offset's standard error: the null residual's rms over the effective samples, one per
// 0.1 s (the mocap fit's width 2h correlates the mocap rate), 3 sigma.
TEST_F(GapEquationError, GyroOffsetShowsInTheRateChannelAndTheSameOffsetRemovesIt) {
  const Stats null = stats(residual("null"), kGyroX);
  const double tol = 3 * null.rms / std::sqrt(4.0 / 0.1);
  const Eigen::MatrixXd before = residual("gyro");
  const Eigen::MatrixXd after = residual("gyro", {{"imu", {{"gyro_bias_rad_s", {0.02, 0, 0}}}}});
  std::printf("gyro offset 0.02: eq_gyro_x residual mean before %+.5f, after %+.5f (tolerance %.4f)\n",
              stats(before, kGyroX).mean, stats(after, kGyroX).mean, tol);
  EXPECT_NEAR(stats(before, kGyroX).mean, 0.02, tol);
  EXPECT_NEAR(stats(after, kGyroX).mean, 0.0, tol);
  EXPECT_LT(std::fabs(stats(before, kGyroY).mean), tol);
  EXPECT_LT(std::fabs(stats(before, kGyroZ).mean), tol);
}

// A 1 ms AS5600 filter delay turns the cyclic's moment by omega tau = 32 deg at 90 rev/s. Seen:
// alpha rms x/y/z null 0.33/0.86/0.29, before 0.59/2.94/0.64, after 0.55/1.06/0.63 rad/s^2;
// the mean square over the null's, summed over the three: 8.45 before, 0.89 after (89 % gone).
// What is left is mostly roll, -0.6 rad/s^2 at 2.5-3.5 s (the cyclic amplitude at its 0.1
// limit), before and after alike; it depends on command_row_lag_s (open).
TEST_F(GapEquationError, EncoderDelayShowsInTheAngularAccelerationAndTheSameDelayRemovesIt) {
  const Eigen::MatrixXd null = residual("null");
  const Eigen::MatrixXd before = residual("encoder");
  const Eigen::MatrixXd after = residual("encoder", {{"encoder", {{"filter_delay_s", {0.001}}}}});
  double ms_null = 0, ms_before = 0, ms_after = 0;
  for (int c : {kAlphaX, kAlphaY, kAlphaZ}) {
    ms_null += std::pow(stats(null, c).rms, 2);
    ms_before += std::pow(stats(before, c).rms, 2);
    ms_after += std::pow(stats(after, c).rms, 2);
    std::printf("%s rms: null %.3f, delay in the data %.3f, also in the model %.3f\n",
                equation_error_channels()[c].name.c_str(), stats(null, c).rms, stats(before, c).rms,
                stats(after, c).rms);
  }
  const double removed = 1 - (ms_after - ms_null) / (ms_before - ms_null);
  std::printf("alpha mean square: null %.3f, before %.3f, after %.3f; excess removed %.1f %%\n", ms_null, ms_before,
              ms_after, 100 * removed);
  EXPECT_GT(ms_before, 3 * ms_null);
  EXPECT_GT(removed, 0.7);
  EXPECT_GT(stats(before, kAlphaY).rms, 2 * stats(null, kAlphaY).rms);
}

TEST_F(GapEquationError, SameInputsGiveBitIdenticalMatrices) {
  const auto g = grid("null");
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::MatrixXd a = equation_error_model(*scenario_, {}, log("null"), g, 1);
  const auto t1 = std::chrono::steady_clock::now();
  const Eigen::MatrixXd b = equation_error_model(*scenario_, {}, log("null"), g, 1);
  std::printf("one equation_error_model on a 4 s log: %.2f s\n", std::chrono::duration<double>(t1 - t0).count());
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), sizeof(double) * a.size()));
}


}  // namespace
}  // namespace hongsim::gap
