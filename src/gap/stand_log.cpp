#include "gap/stand_log.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>

#include "gap/record_checks.h"
#include "gap/replay.h"
#include "physics/powertrain.h"
#include "sim/model.h"
#include "stand/stand_rig.h"

namespace hongsim::gap {
namespace {

constexpr double kDeg = M_PI / 180;

StandPoint point_of(const StandSegment& s, double gamma0_deg) {
  return {s.throttle, s.amplitude, s.phase_deg, gamma0_deg, s.v_axial_m_s, 0.0};
}

}  // namespace

const std::vector<std::string>& stand_log_columns() {
  static const std::vector<std::string> cols = {
      "t", "C", "A", "phi", "rotor_angle", "rotor_speed", "force_x", "force_y", "force_z",
      "torque_x", "torque_y", "torque_z", "battery_v", "battery_a"};
  return cols;
}

io::FlightLog run_stand_protocol(const StandProtocol& p, const EffectOverlay& extra, std::uint64_t seed,
                                 const StandNoise* noise, InPhase in_phase) {
  if (p.segments.empty()) throw std::runtime_error(p.file.string() + ": the protocol has no segments");
  ModelPtr model = load_model(p.model);
  for (const auto& ov : p.overlays) apply_overlay_file(model.get(), ov);
  apply_overlay(model.get(), merge_overlays(p.effects, extra), p.file.string() + ": effects");
  const double dt = model->opt.timestep;
  const long steps_per_sample = std::lround(1.0 / (p.load_cell_rate_hz * dt));
  if (steps_per_sample < 1 || std::fabs(steps_per_sample * dt * p.load_cell_rate_hz - 1) > 1e-6) {
    std::ostringstream os;
    os << p.file.string() << ": load_cell_rate_hz = " << p.load_cell_rate_hz
       << " does not divide the physics rate " << 1 / dt << " Hz";
    throw std::runtime_error(os.str());
  }
  StandOptions options;
  options.spin_up_s = p.spin_up_s;
  options.use_encoder = p.use_encoder;
  std::optional<StandRig> made;
  try {
    made.emplace(std::move(model), options);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(p.file.string() + ": model " + p.model.string() + " is not a test stand: " + e.what());
  }
  StandRig& rig = *made;
  const Powertrain& power = rig.simulation().powertrain();
  const mjData* d = rig.simulation().data();

  const long samples = std::lround(p.duration_s() * p.load_cell_rate_hz);
  io::FlightLog log;
  log.columns = stand_log_columns();
  log.data.assign(log.columns.size(), std::vector<double>(samples));
  auto& col = log.data;

  rig.begin(point_of(p.segments.front(), p.gamma0_deg));
  // The record's rotor angle at time T: its row at or before T, carried on at that row's speed.
  std::vector<double> record_t, record_angle, record_speed;
  if (in_phase.record) {
    record_t = in_phase.record->column("t");
    record_angle = in_phase.record->column("rotor_angle");
    record_speed = in_phase.record->column("rotor_speed");
  }
  auto put_in_phase = [&](double T) {
    const auto it = std::upper_bound(record_t.begin(), record_t.end(), T + 1e-9);
    const std::size_t r = it == record_t.begin() ? 0 : static_cast<std::size_t>(it - record_t.begin()) - 1;
    const double target = record_angle[r] + 0.5 * in_phase.record_angle_lsb_rad + record_speed[r] * (T - record_t[r]);
    rig.shift_rotor_angle(std::remainder(target - rig.rotor_angle_rad(), 2 * M_PI));
  };
  if (in_phase.record) put_in_phase(0.0);
  long step = 0;
  const StandSegment* seg = &p.segments.front();
  for (long k = 0; k < samples; ++k) {
    double force[3] = {0, 0, 0}, torque[3] = {0, 0, 0};
    for (long j = 0; j < steps_per_sample; ++j, ++step) {
      // The command for a step is the segment at the step's start.
      const StandSegment* due = &p.segment_at((static_cast<double>(step) + 1e-6) * dt);
      if (due != seg) {
        seg = due;
        if (in_phase.record) put_in_phase(static_cast<double>(step) * dt);
      }
      rig.advance(point_of(*seg, p.gamma0_deg));
      const StandRig::LoadCellWrench w = rig.load_cell();
      for (int i = 0; i < 3; ++i) { force[i] += w.force_W[i]; torque[i] += w.torque_W[i]; }
    }
    int c = 0;
    col[c++][k] = static_cast<double>(k + 1) / p.load_cell_rate_hz;
    col[c++][k] = seg->throttle;
    col[c++][k] = seg->amplitude;
    col[c++][k] = seg->phase_deg * kDeg;
    const double angle = std::fmod(rig.rotor_angle_rad(), 2 * M_PI);
    col[c++][k] = angle < 0 ? angle + 2 * M_PI : angle;
    // The stand logs the firmware's speed estimate, noise-free model or not: the channels'
    // two-revolution windows take their length from it, and windows from the true speed
    // leaked the 1/rev current ripple differently (a 0.15 A floor where the ADC gives 0.01).
    col[c++][k] = rig.estimated_speed_rad_s();
    for (int i = 0; i < 3; ++i) col[c++][k] = force[i] / steps_per_sample;
    for (int i = 0; i < 3; ++i) col[c++][k] = torque[i] / steps_per_sample;
    col[c++][k] = power.battery_voltage(d);
    col[c++][k] = power.battery_current(d);
  }
  if (!noise) return log;

  auto column = [&](const std::string& name) -> std::vector<double>& {
    for (std::size_t c = 0; c < log.columns.size(); ++c)
      if (log.columns[c] == name) return col[c];
    throw std::logic_error("stand log: no column " + name);
  };
  std::mt19937_64 rng(seed ^ 0x7374616e64ULL);  // "stand": independent of other noise streams
  std::normal_distribution<double> normal(0.0, 1.0);
  auto add = [&](const char* name, double sigma) {
    for (double& x : column(name)) x += sigma * normal(rng);
  };
  for (const char* f : {"force_x", "force_y", "force_z"}) add(f, noise->force_sigma_n);
  for (const char* t : {"torque_x", "torque_y", "torque_z"}) add(t, noise->torque_sigma_n_m);
  add("battery_v", noise->battery_v_sigma);
  add("battery_a", noise->battery_a_sigma);
  add("rotor_speed", noise->speed_sigma_rad_s);
  const double lsb = 2 * M_PI / std::ldexp(1.0, noise->encoder_bits);
  for (double& x : column("rotor_angle")) x = std::floor(x / lsb) * lsb;
  return log;
}

void write_stand_log(const std::filesystem::path& path, const io::FlightLog& log) {
  write_record_csv(path, log, stand_log_columns());
}

io::FlightLog read_stand_log(const std::filesystem::path& path, double protocol_duration_s) {
  io::FlightLog log = io::read_flight_log(path, stand_log_columns());
  // Radians: the encoder angle within [0, 2 pi) (a few LSB of slack), phi within the protocol's
  // +-360 deg.
  check_record(path, log, stand_log_columns(), {{"rotor_angle", -0.01, 6.3}, {"phi", -6.3, 6.3}});
  const auto& t = log.column("t");
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  if (t.back() + 2 * dt < protocol_duration_s) {
    std::ostringstream os;
    os << path.string() << ": column 't', row " << t.size() << ": the log ends at t = " << t.back()
       << " s, before the protocol's " << protocol_duration_s << " s";
    throw std::runtime_error(os.str());
  }
  return log;
}

}  // namespace hongsim::gap
