// Stand protocols and stand logs (issue 12 §2 `synth --stand`): the protocol loader's errors,
// the time-resolved log against StandRig::measure, the load-cell noise, the reader's checks,
// the sensitivity of the log to an encoder delay and an ESC lag, the shipped identification
// protocol's signatures (scenarios/stand/ident_stand.yaml, ~20 s of the file's ~27 s), and
// `synth --stand`'s files.
// Numbers measured on the development machine are in the comments next to their tolerances.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <chrono>
#include <fstream>
#include <numeric>

#include "gap/measurement.h"
#include "gap/stand_channels.h"
#include "gap/stand_log.h"
#include "gap/stand_protocol.h"
#include "gap/synth.h"
#include "sim/model.h"
#include "stand/stand_rig.h"
#include "support/error_of.h"
#include "support/expect_contains.h"
#include "support/scratch_dir.h"

namespace hongsim::gap {
namespace {

using testing_support::error_of;
using testing_support::ScratchDir;
using testing_support::slurp;

constexpr double kDeg = M_PI / 180;
constexpr double kHubAboveLoadCell_m = 0.035;  // test_stand.xml: rotor1_hub pos relative to the site
constexpr double kHoverThrottle = 0.56;        // 11 N on the stand (tests/stand_regression_test.cpp)

std::vector<double>& col(io::FlightLog& log, const std::string& name) {
  for (std::size_t c = 0; c < log.columns.size(); ++c)
    if (log.columns[c] == name) return log.data[c];
  throw std::runtime_error("no column " + name);
}

std::filesystem::path write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

StandProtocol protocol_from(const ScratchDir& dir, const std::string& name, const std::string& yaml) {
  return load_stand_protocol(write_text(dir.path / (name + ".yaml"), yaml));
}

// Mean of a column over rows with t in (from, to].
double mean_over(const io::FlightLog& log, const std::string& c, double from, double to) {
  const auto& t = log.column("t");
  const auto& v = log.column(c);
  double s = 0;
  int n = 0;
  for (std::size_t r = 0; r < t.size(); ++r)
    if (t[r] > from && t[r] <= to) { s += v[r]; ++n; }
  return s / n;
}

// ---------------------------------------------------------------------------------------------
// 1. The protocol loader.

constexpr const char* kGoodProtocol = R"(name: good
spin_up: 0.4
load_cell_rate_hz: 1000
segments:
  - {duration: 0.5, throttle: 0.56}
  - {duration: 0.25, throttle: 0.56, amplitude: 0.08, phase_deg: 90}
  - {duration: 0.25, throttle: 0.7, v_axial_m_s: 2}
)";

TEST(GapStandProtocol, LoadsAGoodFileWithItsDefaults) {
  ScratchDir dir("stand_protocol_good");
  const StandProtocol p = protocol_from(dir, "good", kGoodProtocol);
  EXPECT_EQ(p.name, "good");
  EXPECT_EQ(p.model.filename(), "test_stand.xml");
  EXPECT_TRUE(std::filesystem::exists(p.model));
  ASSERT_EQ(p.segments.size(), 3u);
  EXPECT_DOUBLE_EQ(p.segments[1].amplitude, 0.08);
  EXPECT_DOUBLE_EQ(p.segments[1].phase_deg, 90);
  EXPECT_DOUBLE_EQ(p.segments[2].v_axial_m_s, 2);
  EXPECT_DOUBLE_EQ(p.spin_up_s, 0.4);
  EXPECT_DOUBLE_EQ(p.duration_s(), 1.0);
  EXPECT_TRUE(p.use_encoder);
  // The stand model has no mixer: the aircraft's (mjcf/mixer.xml).
  EXPECT_DOUBLE_EQ(p.gamma0_deg, 49.3);
  EXPECT_EQ(&p.segment_at(0.6), &p.segments[1]);
  EXPECT_EQ(&p.segment_at(5.0), &p.segments[2]);
  // --set reaches protocol keys.
  const StandProtocol q = load_stand_protocol(dir.path / "good.yaml", {"gamma0_deg=40", "effects.esc_lag.tau_s=0.01"});
  EXPECT_DOUBLE_EQ(q.gamma0_deg, 40);
  EXPECT_DOUBLE_EQ(q.effects.at("esc_lag").at("tau_s").at(0), 0.01);
}

TEST(GapStandProtocol, BadFilesAreOneLineErrorsNamingFileLineAndKey) {
  ScratchDir dir("stand_protocol_bad");
  struct Case { const char* what; std::string yaml, expected; };
  const std::vector<Case> cases = {
      {"unknown key", std::string(kGoodProtocol) + "colour: red\n", "bad.yaml:8: unknown key 'colour'"},
      {"unknown segment key", "segments:\n  - {duration: 1, throttle: 0.5, amplitde: 0.1}\n",
       "bad.yaml:2: unknown key 'segments[0].amplitde'"},
      {"negative duration", "segments:\n  - {duration: -1, throttle: 0.5}\n", "key 'segments[0].duration' = -1 is out of range"},
      {"throttle > 1", "segments:\n  - {duration: 1, throttle: 1.2}\n", "key 'segments[0].throttle' = 1.2 is out of range [0, 1]"},
      {"wrong type", "spin_up: fast\nsegments:\n  - {duration: 1, throttle: 0.5}\n", "bad.yaml:1: key 'spin_up': expected a number"},
      {"missing segments", "name: empty\n", "key 'segments' is missing"},
      {"empty segments", "segments: []\n", "key 'segments': expected a non-empty list"},
      {"segment without throttle", "segments:\n  - {duration: 1}\n", "key 'segments[0].throttle' is missing"},
  };
  for (const auto& c : cases) {
    const auto file = write_text(dir.path / "bad.yaml", c.yaml);
    const std::string e = error_of([&] { load_stand_protocol(file); });
    EXPECT_CONTAINS(e, c.expected) << c.what;
    EXPECT_CONTAINS(e, file.string()) << c.what;
    EXPECT_EQ(e.find('\n'), std::string::npos) << c.what << ": not one line: " << e;
  }
}

// ---------------------------------------------------------------------------------------------
// 2. The ideal log agrees with StandRig::measure.

TEST(GapStandLog, IdealLogAveragedOverTheRigsRevolutionsEqualsMeasure) {
  // One steady cyclic segment from the warm state measure() uses (0.6 s spin-up); measure()
  // settles 0.3 s, then averages 20 whole revolutions. The same revolutions are cut from the
  // log by its (true, ideal) rotor angle. The log's samples are 1 ms boxcar means, so its
  // window's edges fall up to half a sample (0.27 rad of the revolution) off measure()'s.
  ScratchDir dir("stand_vs_measure");
  const double C = kHoverThrottle, A = 0.08, phi_deg = 60;
  const StandProtocol p = protocol_from(dir, "steady", "spin_up: 0.6\nsegments:\n  - {duration: 0.6, throttle: 0.56, amplitude: 0.08, phase_deg: 60}\n");
  const io::FlightLog log = run_stand_protocol(p, {}, 1, nullptr);
  ASSERT_EQ(log.rows(), 600u);

  StandRig rig(load_model(bundled_model("test_stand.xml")));
  const StandMeasurement m = rig.measure({C, A, phi_deg, p.gamma0_deg, 0, 0});

  // The revolutions: from the first sample after t = 0.3 s at which blade 1 passes angle 0 (the
  // log's wrapped angle drops), 20 revolutions on.
  const auto& t = log.column("t");
  const auto& angle = log.column("rotor_angle");
  std::vector<std::size_t> wraps;
  for (std::size_t r = 1; r < log.rows(); ++r)
    if (t[r] > 0.3 && angle[r] < angle[r - 1]) wraps.push_back(r);
  ASSERT_GE(wraps.size(), 21u);
  const std::size_t from = wraps[0], to = wraps[20];
  double f[3] = {0, 0, 0}, tq[3] = {0, 0, 0};
  const char* fc[3] = {"force_x", "force_y", "force_z"};
  const char* tc[3] = {"torque_x", "torque_y", "torque_z"};
  for (std::size_t r = from; r < to; ++r)
    for (int i = 0; i < 3; ++i) { f[i] += log.column(fc[i])[r]; tq[i] += log.column(tc[i])[r]; }
  for (int i = 0; i < 3; ++i) { f[i] /= (to - from); tq[i] /= (to - from); }
  // About the hub (measure()'s reference): M_hub = M_site - r x F with r = (0, 0, h).
  const double mx = tq[0] + kHubAboveLoadCell_m * f[1], my = tq[1] - kHubAboveLoadCell_m * f[0];
  const double thrust = f[2], moment = std::hypot(mx, my);
  const double direction_log = std::atan2(my, mx), direction_rig = std::atan2(m.moment_R_n_m[1], m.moment_R_n_m[0]);
  std::printf("[stand vs measure] thrust %.5f vs %.5f N, in-plane moment %.5f vs %.5f N m, direction %.3f vs %.3f deg, "
              "speed %.3f vs %.3f rad/s, shaft torque %.5f vs %.5f N m\n",
              thrust, m.thrust_n, moment, m.moment_n_m, direction_log / kDeg, direction_rig / kDeg,
              mean_over(log, "rotor_speed", t[from - 1], t[to - 1]), m.speed_rad_s, tq[2], m.shaft_torque_n_m);
  // Measured: thrust 9.96350 vs 9.96348 N, moment 0.40347 vs 0.40349 N m, direction -27.425
  // vs -27.498 deg, speed 543.339 (the estimate) vs 543.958 rad/s, shaft torque -0.22544 vs -0.22559 N m. The
  // differences are the window edges' share of the 1/rev content; tolerances ~5x them.
  EXPECT_NEAR(thrust, m.thrust_n, 2e-4);
  EXPECT_NEAR(moment, m.moment_n_m, 2e-4);
  EXPECT_NEAR(std::remainder(direction_log - direction_rig, 2 * M_PI) / kDeg, 0.0, 0.4);
  // The log carries the firmware's speed estimate, as the stand logs it: 543.339 against the
  // true 543.958 rad/s (0.11 % low).
  EXPECT_NEAR(mean_over(log, "rotor_speed", t[from - 1], t[to - 1]), m.speed_rad_s, 1.0);
  EXPECT_NEAR(tq[2], m.shaft_torque_n_m, 1e-3);
}

// ---------------------------------------------------------------------------------------------
// 3. Load-cell noise.

TEST(GapStandLog, MeasuredMinusIdealHasTheStatedSigmaAndTheSeedDecides) {
  ScratchDir dir("stand_noise");
  const StandProtocol p = protocol_from(dir, "noise", "spin_up: 0.3\nsegments:\n  - {duration: 1.0, throttle: 0.56, amplitude: 0.05}\n");
  const StandNoise nz;
  const io::FlightLog ideal = run_stand_protocol(p, {}, 7, nullptr);
  const io::FlightLog a = run_stand_protocol(p, {}, 7, &nz);
  const io::FlightLog a_again = run_stand_protocol(p, {}, 7, &nz);
  const io::FlightLog b = run_stand_protocol(p, {}, 8, &nz);
  EXPECT_EQ(a.data, a_again.data);  // same seed: bit-identical
  EXPECT_NE(a.column("force_z"), b.column("force_z"));
  EXPECT_EQ(a.column("C"), b.column("C"));  // the commands carry no noise

  struct Stated { const char* col; double sigma; };
  const Stated stated[] = {{"force_x", nz.force_sigma_n},       {"force_y", nz.force_sigma_n},
                           {"force_z", nz.force_sigma_n},       {"torque_x", nz.torque_sigma_n_m},
                           {"torque_y", nz.torque_sigma_n_m},   {"torque_z", nz.torque_sigma_n_m},
                           {"battery_v", nz.battery_v_sigma},   {"battery_a", nz.battery_a_sigma}};
  // 1000 samples: the sample standard deviation's own sigma is sigma / sqrt(2 n) = 2.2 %; 4 of those.
  const double n = static_cast<double>(ideal.rows());
  for (const auto& s : stated) {
    double sum = 0, sq = 0;
    for (std::size_t r = 0; r < ideal.rows(); ++r) {
      const double e = a.column(s.col)[r] - ideal.column(s.col)[r];
      sum += e;
      sq += e * e;
    }
    const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
    std::printf("[noise] %-9s stated %.3g, measured sd %.4g (%.3f of stated), mean %.2g\n", s.col, s.sigma, sd, sd / s.sigma, mean);
    EXPECT_NEAR(sd / s.sigma, 1.0, 4 / std::sqrt(2 * n)) << s.col;
    EXPECT_NEAR(mean, 0.0, 4 * s.sigma / std::sqrt(n)) << s.col;
  }
  // The encoder: quantised down to the 12-bit count.
  const double lsb = 2 * M_PI / 4096;
  for (std::size_t r = 0; r < ideal.rows(); ++r) {
    const double q = a.column("rotor_angle")[r], x = ideal.column("rotor_angle")[r];
    ASSERT_LE(q, x);
    ASSERT_GT(q, x - lsb);
    ASSERT_NEAR(std::remainder(q / lsb, 1.0), 0.0, 1e-6);
  }
}

// ---------------------------------------------------------------------------------------------
// 4. The reader.

class GapStandLogReader : public ::testing::Test {
 protected:
  ScratchDir dir{"stand_reader"};
  static const io::FlightLog& valid_log() {
    static const io::FlightLog log = [] {
      ScratchDir d("stand_reader_valid");
      const StandProtocol p = protocol_from(d, "short", "spin_up: 0.1\nsegments:\n  - {duration: 0.2, throttle: 0.5, amplitude: 0.05, phase_deg: 180}\n");
      StandNoise nz;
      return run_stand_protocol(p, {}, 3, &nz);
    }();
    return log;
  }
  std::string error(const io::FlightLog& log, double duration = 0.2) {
    const auto p = dir.path / "stand_log.csv";
    write_measured_log(p, log);  // every column as given, extra or missing
    const std::string e = error_of([&] { read_stand_log(p, duration); });
    EXPECT_EQ(e.find('\n'), std::string::npos) << "not one line: " << e;
    if (!e.empty()) {
      EXPECT_CONTAINS(e, "stand_log.csv");
    }
    return e;
  }
};

TEST_F(GapStandLogReader, AcceptsAValidLogWithExtraColumns) {
  io::FlightLog log = valid_log();
  EXPECT_EQ(error(log), "");
  log.columns.insert(log.columns.begin() + 2, "operator_note");
  log.data.insert(log.data.begin() + 2, std::vector<double>(log.rows(), 720.0));  // degree-like: not its business
  EXPECT_EQ(error(log), "");
  // write_stand_log round-trips bit-exact and drops the extra column.
  const auto p = dir.path / "written.csv";
  write_stand_log(p, log);
  const io::FlightLog back = read_stand_log(p, 0.2);
  EXPECT_EQ(back.columns, stand_log_columns());
  EXPECT_EQ(back.column("torque_y"), log.column("torque_y"));
}

TEST_F(GapStandLogReader, RejectsBadLogsNamingColumnAndRow) {
  {
    io::FlightLog log = valid_log();
    log.data.erase(log.data.begin() + 8);  // force_z
    log.columns.erase(log.columns.begin() + 8);
    EXPECT_CONTAINS(error(log), "force_z");
  }
  {
    io::FlightLog log = valid_log();
    col(log, "t")[50] = col(log, "t")[49];
    EXPECT_CONTAINS(error(log), "column 't', row 51: time does not increase");
  }
  {
    io::FlightLog log = valid_log();
    col(log, "torque_x")[12] = std::nan("");
    EXPECT_CONTAINS(error(log), "column 'torque_x', row 13: not a finite number");
  }
  {
    io::FlightLog log = valid_log();
    for (double& x : col(log, "phi")) x /= kDeg;  // 180 deg logged as degrees
    EXPECT_CONTAINS(error(log), "column 'phi', row 1: value 180 is outside [-6.3, 6.3]: expected radians");
  }
  {
    io::FlightLog log = valid_log();
    for (double& x : col(log, "rotor_angle")) x /= kDeg;
    const std::string e = error(log);
    EXPECT_CONTAINS(e, "column 'rotor_angle', row");
    EXPECT_CONTAINS(e, "expected radians");
  }
  EXPECT_CONTAINS(error(valid_log(), 0.5), "the log ends at t = 0.2 s, before the protocol's 0.5 s");
  EXPECT_CONTAINS(error(valid_log(), 0.5), "column 't', row 200");
}

// ---------------------------------------------------------------------------------------------
// 5. Sensitivity: an encoder delay rotates the moment by omega tau; an ESC lag delays the speed.

// A real stand's log starts at an arbitrary rotor angle, and a model whose speed differs drifts
// from the record's angle. A replay in phase with the record turns the model's rotor to the
// record's logged angle at the start and at every change. Without cyclic the spinning rotor is
// axisymmetric, so a record whose rotor ran 1 rad ahead is matched to its noise once put in
// phase, and not at all by the timed replay. With cyclic the rotor's state is locked to the
// law's phase, and a turn off the record's quantised angle (half an LSB) costs a little: the
// whole protocol replayed in phase with a record of the same model stays within 3x its noise.
TEST(GapStandLog, ReplayInPhaseWithTheRecordMatchesIt) {
  const StandProtocol p = load_stand_protocol(std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "stand" / "ident_stand.yaml");
  StandProtocol steps = p;  // the throttle steps without cyclic
  steps.segments.resize(4);
  for (const auto& s : steps.segments) ASSERT_EQ(s.amplitude, 0.0);
  const StandNoise nz;
  const double lsb = 2 * M_PI / std::ldexp(1.0, nz.encoder_bits);
  auto torque_x_rms = [&](const io::FlightLog& rec, const io::FlightLog& model) {
    const std::vector<double> grid = stand_grid(rec, 50);
    const int tx = stand_channel_index("torque_x");
    return std::sqrt((stand_channel_matrix(rec, grid).col(tx) - stand_channel_matrix(model, grid).col(tx)).array().square().mean());
  };
  const io::FlightLog ideal = run_stand_protocol(steps, {}, 5, nullptr);
  // 1 rad ahead: flown in phase with a log whose angles are 1 rad on (turned once at the start,
  // by the symmetry not again).
  io::FlightLog ahead_guide = ideal;
  ASSERT_EQ(ahead_guide.columns[4], "rotor_angle");
  for (double& a : ahead_guide.data[4]) a = std::fmod(a + 1.0, 2 * M_PI);
  const io::FlightLog ahead = run_stand_protocol(steps, {}, 6, &nz, InPhase{&ahead_guide, 0});
  const io::FlightLog ahead_in_phase = run_stand_protocol(steps, {}, 99, nullptr, InPhase{&ahead, lsb});
  EXPECT_NEAR(std::remainder(ahead_in_phase.column("rotor_angle")[500] - ahead_guide.column("rotor_angle")[500], 2 * M_PI), 0.0,
              2 * lsb);
  const double rms_ahead = torque_x_rms(ahead, ahead_in_phase), rms_timed = torque_x_rms(ahead, ideal);

  const io::FlightLog record = run_stand_protocol(p, {}, 5, &nz);
  const double rms_noise = torque_x_rms(record, run_stand_protocol(p, {}, 5, nullptr));
  const double rms_in_phase = torque_x_rms(record, run_stand_protocol(p, {}, 99, nullptr, InPhase{&record, lsb}));
  std::printf("[stand phase] torque_x residual: throttle steps 1 rad ahead, put in phase %.3g N m, timed %.3g N m; "
              "the whole protocol in phase with a record of the same model %.3g N m, its noise %.3g N m\n",
              rms_ahead, rms_timed, rms_in_phase, rms_noise);
  // The load cell's 2.5e-4 N m over a two-revolution window (~23 samples): ~5e-5.
  EXPECT_LT(rms_ahead, 1e-4);
  EXPECT_GT(rms_timed, 20 * rms_ahead);
  EXPECT_LT(rms_in_phase, 3 * rms_noise);
}

TEST(GapStandLog, EncoderDelayRotatesTheMomentByOmegaTau) {
  ScratchDir dir("stand_encoder_delay");
  const StandProtocol p = protocol_from(dir, "cyclic", "spin_up: 0.6\nsegments:\n  - {duration: 0.6, throttle: 0.56, amplitude: 0.08, phase_deg: 0}\n");
  const double tau = 0.001;
  const io::FlightLog nominal = run_stand_protocol(p, {}, 1, nullptr);
  const io::FlightLog delayed = run_stand_protocol(p, {{"encoder", {{"filter_delay_s", {tau}}}}}, 1, nullptr);
  auto direction = [](const io::FlightLog& log) {
    return std::atan2(mean_over(log, "torque_y", 0.3, 0.6), mean_over(log, "torque_x", 0.3, 0.6));
  };
  const double omega = mean_over(nominal, "rotor_speed", 0.3, 0.6);
  const double rotation = std::remainder(direction(delayed) - direction(nominal), 2 * M_PI);
  const double m0 = std::hypot(mean_over(nominal, "torque_y", 0.3, 0.6), mean_over(nominal, "torque_x", 0.3, 0.6));
  const double m1 = std::hypot(mean_over(delayed, "torque_y", 0.3, 0.6), mean_over(delayed, "torque_x", 0.3, 0.6));
  std::printf("[encoder delay] omega %.1f rad/s, omega*tau %.2f deg, moment rotated %.2f deg; |M| %.4f -> %.4f N m\n",
              omega, omega * tau / kDeg, rotation / kDeg, m0, m1);
  // Measured: omega 544.2 rad/s, omega tau 31.18 deg, rotated 31.03 deg (in the spin direction:
  // the law fires late by tau); |M| 0.4035 -> 0.4043 N m.
  EXPECT_NEAR(rotation / kDeg, omega * tau / kDeg, 1.0);
  EXPECT_NEAR(m1 / m0, 1.0, 0.01);
}

// The mean delay of a step response, integral of (1 - y) with y the response normalised from
// its level before the step to its level at the end of the window: for a linear system the
// first moment of its impulse response, so cascaded lags add their time constants.
double mean_step_delay(const io::FlightLog& log, const std::string& c, double t_step, double t_end) {
  const double before = mean_over(log, c, t_step - 0.1, t_step), after = mean_over(log, c, t_end - 0.05, t_end);
  const auto& t = log.column("t");
  const auto& v = log.column(c);
  double area = 0;
  for (std::size_t r = 1; r < t.size(); ++r)
    if (t[r] > t_step && t[r] <= t_end) area += (1 - (v[r] - before) / (after - before)) * (t[r] - t[r - 1]);
  return area;
}

TEST(GapStandLog, EscLagDelaysTheSpeedResponseToAThrottleStep) {
  ScratchDir dir("stand_esc_lag");
  const StandProtocol p = protocol_from(dir, "step", "spin_up: 0.6\nsegments:\n  - {duration: 0.2, throttle: 0.5}\n  - {duration: 0.8, throttle: 0.6}\n");
  const double tau = 0.02;
  const io::FlightLog nominal = run_stand_protocol(p, {}, 1, nullptr);
  const io::FlightLog lagged = run_stand_protocol(p, {{"esc_lag", {{"tau_s", {tau}}}}}, 1, nullptr);
  const double d0 = mean_step_delay(nominal, "rotor_speed", 0.2, 1.0), d1 = mean_step_delay(lagged, "rotor_speed", 0.2, 1.0);
  const double i0 = mean_step_delay(nominal, "battery_a", 0.2, 1.0), i1 = mean_step_delay(lagged, "battery_a", 0.2, 1.0);
  std::printf("[esc lag] speed step %.1f -> %.1f rad/s; mean delay of the speed %.2f -> %.2f ms (+%.2f ms, tau %.0f ms); "
              "of the battery current %.2f -> %.2f ms\n",
              mean_over(nominal, "rotor_speed", 0.1, 0.2), mean_over(nominal, "rotor_speed", 0.95, 1.0), d0 * 1e3,
              d1 * 1e3, (d1 - d0) * 1e3, tau * 1e3, i0 * 1e3, i1 * 1e3);
  // Measured: 499.7 -> 586.2 rad/s, mean delay 83.12 -> 102.76 ms: +19.64 ms for a 20 ms lag.
  EXPECT_NEAR(d1 - d0, tau, 0.1 * tau);
}

// ---------------------------------------------------------------------------------------------
// The shipped protocol: every stand-side library entry moves the stand channels beyond the
// load-cell noise, and no two move them alike.

TEST(GapStandIdentProtocol, EachLibraryEntryLeavesItsOwnSignature) {
  const StandProtocol p = load_stand_protocol(std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "stand" / "ident_stand.yaml");
  EXPECT_NEAR(p.duration_s(), 11.5, 1e-9);
  const StandNoise nz;
  const auto started = std::chrono::steady_clock::now();
  const io::FlightLog ideal = run_stand_protocol(p, {}, 1, nullptr);
  std::printf("[ident_stand] run_stand_protocol: %.0f ms for %.1f s (+%.1f s spin-up)\n",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count(),
              p.duration_s(), p.spin_up_s);
  const std::vector<double> grid = stand_grid(ideal, 50);
  const Eigen::MatrixXd y0 = stand_channel_matrix(ideal, grid);
  ASSERT_EQ(y0.cols(), static_cast<Eigen::Index>(stand_channels().size()));
  EXPECT_EQ(stand_regressors(ideal, grid).front().values.size(), grid.size());
  // The floor: two measured records against the ideal one in phase with each (the same seed
  // draws the same start), per channel.
  const Eigen::MatrixXd m1 = stand_channel_matrix(run_stand_protocol(p, {}, 1, &nz), grid);
  const Eigen::MatrixXd m2 = stand_channel_matrix(run_stand_protocol(p, {}, 2, &nz), grid);
  const Eigen::MatrixXd y2 = stand_channel_matrix(run_stand_protocol(p, {}, 2, nullptr), grid);
  const Eigen::VectorXd floor = (((m1 - y0).array().square() + (m2 - y2).array().square()).colwise().mean() / 2).sqrt();
  struct Entry { const char* name; EffectOverlay overlay; };
  const std::vector<Entry> entries = {
      {"esc_lag 10 ms", {{"esc_lag", {{"tau_s", {0.01}}}}}},
      {"encoder_delay 1 ms", {{"encoder", {{"filter_delay_s", {0.001}}}}}},
      {"encoder_offset 3 deg", {{"encoder", {{"offset_residual_deg", {3.0}}}}}},
      {"hinge_friction 8e-3 N m", {{"blade_hinge", {{"frictionloss_nm", {0.008}}}}}},
      {"blade_imbalance 2 g", {{"blade_mass_imbalance", {{"delta_kg", {0.002}}}}}},
      {"thrust_loss 0.1", {{"rotor_thrust_loss", {{"fraction", {0.1, 0.0}}}}}},
      {"battery 0.1 ohm", {{"battery", {{"internal_resistance_ohm", {0.1}}}}}},
      {"motor_kv 430 rpm/V", {{"motor_esc", {{"kv_rpm_per_v", {430.0}}}}}},
      {"motor resistance 0.2 ohm", {{"motor_esc", {{"resistance_ohm", {0.2}}}}}},
  };
  std::vector<Eigen::VectorXd> signature;
  for (const auto& e : entries) {
    const Eigen::MatrixXd s = (stand_channel_matrix(run_stand_protocol(p, e.overlay, 1, nullptr), grid) - y0).array().rowwise() /
                              floor.transpose().array();
    Eigen::VectorXd per_channel = s.array().square().colwise().mean();
    std::vector<int> order(per_channel.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return per_channel[a] > per_channel[b]; });
    std::printf("[ident_stand] %-24s mean square over the floor %10.1f; mostly", e.name, per_channel.mean());
    for (int k = 0; k < 3; ++k) std::printf(" %s %.0f%%", stand_channels()[order[k]].name.c_str(), 100 * per_channel[order[k]] / per_channel.sum());
    std::printf("\n");
    EXPECT_GT(per_channel.mean(), 4.0) << e.name;
    signature.push_back(Eigen::Map<const Eigen::VectorXd>(s.data(), s.size()));
  }
  for (std::size_t i = 0; i < entries.size(); ++i)
    for (std::size_t j = i + 1; j < entries.size(); ++j) {
      const double cosine = signature[i].dot(signature[j]) / (signature[i].norm() * signature[j].norm());
      if (std::fabs(cosine) > 0.5) std::printf("[ident_stand] |cos| %.2f: %s / %s\n", std::fabs(cosine), entries[i].name, entries[j].name);
      EXPECT_LT(std::fabs(cosine), 0.95) << entries[i].name << " / " << entries[j].name;
    }
  // The stand carries rotor 1 only: rotor_thrust_loss's second value changes nothing.
  EXPECT_EQ(run_stand_protocol(p, {{"rotor_thrust_loss", {{"fraction", {0.0, 0.3}}}}}, 1, nullptr).data, ideal.data);
  std::printf("[ident_stand] floor:");
  for (std::size_t c = 0; c < stand_channels().size(); ++c) std::printf(" %s %.3g", stand_channels()[c].name.c_str(), floor[c]);
  std::printf("\n");
}

// ---------------------------------------------------------------------------------------------
// 6. `synth --stand`.

TEST(GapStandSynth, WritesTheStandLogAndHidesTheTruth) {
  ScratchDir dir("stand_synth");
  write_text(dir.path / "p.yaml", "spin_up: 0.2\nsegments:\n  - {duration: 0.3, throttle: 0.56, amplitude: 0.05}\n");
  const auto truth = write_text(dir.path / "truth_in.yaml", "effects: {esc_lag: {tau_s: 0.0123457}}\n");
  StandSynthOptions o;
  o.protocol = dir.path / "p.yaml";
  o.truth = {truth};
  o.seed = 4;
  o.out_dir = dir.path / "out";
  const auto log_csv = synthesize_stand(o);
  EXPECT_EQ(log_csv, o.out_dir / "log.csv");
  for (const char* f : {"log.csv", "log.json", "truth/overlay.yaml", "truth/truth.json"})
    EXPECT_TRUE(std::filesystem::exists(o.out_dir / f)) << f;
  const io::FlightLog log = read_stand_log(log_csv, 0.3);
  EXPECT_EQ(log.columns, stand_log_columns());
  EXPECT_EQ(log.rows(), 300u);
  const std::string side = slurp(o.out_dir / "log.json");
  EXPECT_EQ(side.find("0.0123457"), std::string::npos) << side;
  EXPECT_EQ(side.find("esc_lag"), std::string::npos) << side;
  EXPECT_CONTAINS(slurp(o.out_dir / "truth" / "truth.json"), "esc_lag.tau_s");
  EXPECT_CONTAINS(slurp(o.out_dir / "truth" / "truth.json"), "0.0123457");
  // The same seed writes the same bytes.
  StandSynthOptions again = o;
  again.out_dir = dir.path / "again";
  synthesize_stand(again);
  EXPECT_EQ(slurp(again.out_dir / "log.csv"), slurp(o.out_dir / "log.csv"));
}

}  // namespace
}  // namespace hongsim::gap
