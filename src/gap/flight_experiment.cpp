#include "gap/flight_experiment.h"

#include <cmath>
#include <stdexcept>

#include "gap/equation_error.h"
#include "gap/measured_log.h"
#include "gap/replay.h"
#include "sim/metrics.h"
#include "stand/parallel_jobs.h"

namespace hongsim::gap {

FlightComparison flight_comparison(const std::string& name) {
  if (name == "output") return FlightComparison::output;
  if (name == "equation") return FlightComparison::equation;
  if (name == "both") return FlightComparison::both;
  throw std::runtime_error("gap: --compare must be output, equation or both, not '" + name + "'");
}

FlightExperiment::FlightExperiment(Scenario scenario, FlightComparison comparison, bool model_noise)
    : scenario_(std::move(scenario)), comparison_(comparison), model_noise_(model_noise) {
  if (output()) channels_ = residual_channels();
  if (equation()) channels_.insert(channels_.end(), equation_error_channels().begin(), equation_error_channels().end());
}

const std::vector<ChannelInfo>& FlightExperiment::channels() const { return channels_; }

namespace {
Eigen::MatrixXd side_by_side(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.cols() == 0) return b;
  if (b.cols() == 0) return a;
  Eigen::MatrixXd m(a.rows(), a.cols() + b.cols());
  m << a, b;
  return m;
}
}  // namespace

ModelPtr FlightExperiment::nominal_model() const {
  // As the flight rig builds it: MJCF, the scenario's overlay files, then its effects.
  ModelPtr m = load_model(scenario_.model);
  for (const auto& ov : scenario_.overlays) apply_overlay_file(m.get(), ov);
  apply_overlay(m.get(), scenario_.effects, "nominal model");
  return m;
}

io::FlightLog FlightExperiment::read_record(const std::filesystem::path& path) const {
  return read_measured_log(path, scenario_.duration_s);
}

std::vector<double> FlightExperiment::grid(const io::FlightLog& record, double rate_hz) const {
  return comparison_grid(record, 0.0, rate_hz);
}

Eigen::MatrixXd FlightExperiment::data_channels(const io::FlightLog& record, const std::vector<double>& grid) const {
  return side_by_side(output() ? channel_matrix(record, grid) : Eigen::MatrixXd(grid.size(), 0),
                      equation() ? equation_error_measured(record, grid) : Eigen::MatrixXd(grid.size(), 0));
}

Experiment::ModelRun FlightExperiment::run_model(const EffectOverlay& extra, std::uint64_t seed,
                                                 const std::filesystem::path& work) const {
  // Equation error alone needs no re-flight: the record is the trajectory.
  if (!output()) return {extra, seed, io::FlightLog{}};
  if (model_noise_) return {extra, seed, replay(scenario_, extra, seed, work)};
  // Without noise: the IMU's white noise, turn-on bias and bias walk, the estimator's mocap,
  // velocity and attitude noise and the log's measurement noise off. A constant gyro offset
  // (imu.gyro_bias_rad_s) is a parameter, not noise, and stays.
  Scenario quiet = scenario_;
  quiet.estimator.mocap_noise_m = 0;
  quiet.estimator.velocity_noise_m_s = 0;
  quiet.estimator.attitude_noise_rad = 0;
  EffectOverlay imu_quiet;
  for (const char* key : {"gyro_noise_density", "accel_noise_density", "gyro_bias_sigma", "accel_bias_sigma",
                          "gyro_bias_walk", "accel_bias_walk"})
    imu_quiet["imu"][key] = {0.0};
  MeasurementNoise none;
  none.position_sigma_m = none.attitude_sigma_rad = none.velocity_sigma_m_s = 0;
  none.battery_v_sigma = none.battery_a_sigma = 0;
  return {extra, seed, replay(quiet, merge_overlays(extra, imu_quiet), seed, work, none)};
}

Eigen::MatrixXd FlightExperiment::model_channels(const ModelRun& run, const io::FlightLog& record,
                                                 const std::vector<double>& grid) const {
  return side_by_side(output() ? channel_matrix(run.log, grid) : Eigen::MatrixXd(grid.size(), 0),
                      equation() ? equation_error_model(scenario_, run.extra, record, grid, run.seed)
                                 : Eigen::MatrixXd(grid.size(), 0));
}

Eigen::MatrixXd FlightExperiment::run_and_read(const EffectOverlay& extra, std::uint64_t seed,
                                               const std::filesystem::path& work, const io::FlightLog& record,
                                               const std::vector<double>& grid, int threads, ModelRun& run) const {
  if (threads < 2 || !output() || !equation()) return Experiment::run_and_read(extra, seed, work, record, grid, threads, run);
  Eigen::MatrixXd equation_part;
  run_parallel(2, 2, [&](int part) {
    if (part == 0) run = run_model(extra, seed, work);
    else equation_part = equation_error_model(scenario_, extra, record, grid, seed);
  });
  return side_by_side(channel_matrix(run.log, grid), equation_part);
}

io::FlightLog FlightExperiment::simulate(const EffectOverlay& extra, std::uint64_t seed,
                                         const std::filesystem::path& work) const {
  // A re-flight is logged as the aircraft logs it, noise included: it is a record already.
  return replay(scenario_, extra, seed, work);
}

std::vector<Regressor> FlightExperiment::regressors(const io::FlightLog& record, const std::vector<double>& grid) const {
  return regime_regressors(record, grid);
}

nlohmann::json FlightExperiment::metrics(const io::FlightLog& log) const {
  nlohmann::json j = nlohmann::json::object();
  if (log.rows() == 0) return j;  // no re-flight (equation error alone)
  for (const auto& m : compute_metrics(log, scenario_.metrics))
    j[m.id] = std::isnan(m.value) ? nlohmann::json() : nlohmann::json(m.value);
  return j;
}

}  // namespace hongsim::gap
