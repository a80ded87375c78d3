#include "bench/bench.h"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsw/cyclic_throttle.h"
#include "fsw/rate_timer.h"
#include "fsw/rotor_angle_estimator.h"
#include "io/json_file.h"
#include "physics/blade_element_rotor.h"
#include "physics/rotor_geometry.h"
#include "sensors/encoder.h"
#include "sensors/sensor_config.h"
#include "sim/flight_rig.h"
#include "sim/hold_weld.h"
#include "sim/scenario.h"
#include "sim/model.h"
#include "sim/mujoco_errors.h"
#include "sim/simulation.h"

namespace hongsim {
namespace {

using Clock = std::chrono::steady_clock;

// Rotor speed both models start from before settling: ~ hover, sqrt(11 N / k_T 3.9e-5).
constexpr double kInitialSpinRadS = 530.0;

enum class Mode { kEffects = 0, kEffectsOff = 1, kBare = 2 };
constexpr int kModes = 3;
const char* mode_name(int m) {
  static const char* names[kModes] = {"effects", "effects_off", "bare"};
  return names[m];
}

// A model with its host, stepped the way its users step it.
class BenchCase {
 public:
  virtual ~BenchCase() = default;
  virtual Simulation& sim() { return *sim_; }
  virtual const char* name() const = 0;
  virtual std::string mjcf() const = 0;
  virtual std::string driver() const = 0;
  // One physics step with all effects on and the model's host (flight-side code) running.
  virtual void step_effects() = 0;
  // Simulated time with effects on before timing starts.
  virtual double settle_s(const BenchOptions& o) const { return o.settle_s; }
  // A free-flying case falls without its effects: its effects_off and bare chunks replay
  // the same short stretch from the settled state instead of continuing (0: continue).
  virtual long reference_replay_steps() const { return 0; }

 protected:
  std::unique_ptr<Simulation> sim_;
};

// Hong He held in the air by the weld (z = 1 m, hover attitude, tail down), both rotors at
// constant hover throttle, elevon servos commanded to 0. No flight software yet: the
// throttle is constant, so the host costs nothing.
class HongHeCase final : public BenchCase {
 public:
  explicit HongHeCase(const BenchOptions& o) {
    sim_ = std::make_unique<Simulation>(load_model(bundled_model("hong_he.xml")), "bench hong_he");
    Simulation& s = *sim_;
    const double p_W[3] = {0, 0, 1}, q_WB[4] = {0, 1, 0, 0};
    hold_airframe(s.mutable_model(), s.data(), p_W, q_WB);
    for (const RotorRef& r : find_rotors(s.model())) s.data()->qvel[r.spin_dof] = kInitialSpinRadS;
    for (int i = 0; i < s.n_rotors(); ++i) s.set_throttle(i, o.throttle);
    for (int j = 0; j < s.n_elevons(); ++j) s.set_servo(j, 0.0);
    s.set_acc_sensor_rate(imu_params_from_model(s.model()).rate_hz);  // as in flight (runner)
    char text[320];
    std::snprintf(text, sizeof text,
                  "held by weld 'hold' at z = 1 m, quat (0 1 0 0); both rotors at constant throttle %.3f "
                  "from %.0f rad/s, settled %.2f s; servos at 0; accelerometer at the IMU rate; no flight software",
                  o.throttle, kInitialSpinRadS, o.settle_s);
    driver_ = text;
  }
  const char* name() const override { return "hong_he"; }
  std::string mjcf() const override { return "mjcf/hong_he.xml"; }
  std::string driver() const override { return driver_; }
  void step_effects() override { sim_->step(); }

 private:
  std::string driver_;
};

// The test stand driven as StandRig drives it: AS5600 encoder at 910 Hz, rotor angle
// estimator, the cyclic throttle law U = C + A cos(theta - phi) updated at 1 kHz.
class StandCase final : public BenchCase {
 public:
  explicit StandCase(const BenchOptions& o)
      : encoder_(EncoderParams{}), mixer_timer_(1000.0),
        cmd_{o.throttle, o.stand_amplitude, 0.0, 0.0} {
    sim_ = std::make_unique<Simulation>(load_model(bundled_model("test_stand.xml")), "bench stand");
    encoder_ = Encoder(encoder_params_from_model(sim_->model()));
    rotor_ = find_rotors(sim_->model()).at(0);
    sim_->data()->qvel[rotor_.spin_dof] = kInitialSpinRadS;
    char text[256];
    std::snprintf(text, sizeof text,
                  "cyclic law C = %.3f, A = %.3f, phi = 0, from the AS5600 encoder (910 Hz) via the angle "
                  "estimator at the 1 kHz mixer rate, as StandRig; from %.0f rad/s, settled %.2f s",
                  o.throttle, o.stand_amplitude, kInitialSpinRadS, o.settle_s);
    driver_ = text;
  }
  const char* name() const override { return "stand"; }
  std::string mjcf() const override { return "mjcf/test_stand.xml"; }
  std::string driver() const override { return driver_; }
  void step_effects() override {
    Simulation& s = *sim_;
    mjData* d = s.data();
    s.step1();
    const double angle = rotor_.spin_sign * d->qpos[rotor_.spin_qpos];
    EncoderReading reading;
    if (encoder_.update(angle, d->time, reading)) estimator_.on_reading(reading);
    if (mixer_timer_.due(d->time))
      s.set_throttle(0, cyclic_throttle(cmd_, estimator_.angle_at(d->time), rotor_.spin_sign));
    s.apply_effects();
    s.step2();
  }

 private:
  RotorRef rotor_{};
  Encoder encoder_;
  RotorAngleEstimator estimator_;
  RateTimer mixer_timer_;
  CyclicCommand cmd_;
  std::string driver_;
};

// The closed-loop figure of eight (issue 3): scenarios/figure8_<actuation>.yaml flown by
// FlightRig exactly as `hongsim run` flies it (flight software at its rates, mixer plugin,
// airframe aerodynamics), timed from flight time 2.5 s, when the vehicle is on the path.
class Figure8Case final : public BenchCase {
 public:
  Figure8Case(const std::string& actuation, const std::string& rotor_model)
      : name_("figure8_" + actuation + (rotor_model == "quasi_steady" ? "_quasi_steady" : "")),
        scenario_(load_scenario(std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / ("figure8_" + actuation + ".yaml"),
                                {"rotor_model=" + rotor_model})),
        rig_(std::make_unique<FlightRig>(scenario_, scenario_.seed)) {}
  Simulation& sim() override { return rig_->sim(); }
  const char* name() const override { return name_.c_str(); }
  std::string mjcf() const override {
    return scenario_.rotor_model == "quasi_steady" ? "mjcf/hong_he.xml, quasi_steady rotor (sim/quasi_steady_model.h)"
                                                   : "mjcf/hong_he.xml";
  }
  std::string driver() const override {
    return "scenarios/figure8_" + scenario_.actuation + ".yaml (rotor_model " + scenario_.rotor_model +
           ") flown closed loop by FlightRig (as hongsim run: " + scenario_.actuation +
           " mixer plugin, PX4-style controllers at their rates); timed from flight time 2.5 s; effects_off and "
           "bare replay 0.2 s from the same state each chunk (without thrust the vehicle falls)";
  }
  void step_effects() override { rig_->step(); }
  double settle_s(const BenchOptions&) const override { return rig_->t0() + 2.5; }
  long reference_replay_steps() const override {
    return std::lround(0.2 / rig_->sim().model()->opt.timestep);
  }

 private:
  std::string name_;
  Scenario scenario_;
  std::unique_ptr<FlightRig> rig_;
};

const std::array<const char*, 5> kBenchModels = {"stand", "hong_he", "figure8_sea", "figure8_cea",
                                                 "figure8_sea_quasi_steady"};
constexpr const char* kQuasiSteadySuffix = "_quasi_steady";
constexpr double kQuasiSteadyRtfRatioMin = 30;  // issue 15: the reduced rotor against the blade-resolved one

bool is_quasi_steady(const std::string& name) {
  const std::string suffix = kQuasiSteadySuffix;
  return name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The blade-resolved row a quasi_steady row is measured against (null if not in this run).
const BenchResult* blade_resolved_row(const std::vector<BenchResult>& results, const std::string& name) {
  const std::string base = name.substr(0, name.size() - std::string(kQuasiSteadySuffix).size());
  for (const BenchResult& r : results)
    if (r.name == base && r.effects.steps) return &r;
  return nullptr;
}

void check_known(const std::string& name) {
  std::string known;
  for (const char* k : kBenchModels) {
    if (name == k) return;
    known += known.empty() ? k : std::string(", ") + k;
  }
  throw std::runtime_error("bench: unknown model '" + name + "' (known: " + known + ")");
}

std::unique_ptr<BenchCase> make_case(const std::string& name, const BenchOptions& o) {
  check_known(name);
  if (name == "stand") return std::make_unique<StandCase>(o);
  if (name == "hong_he") return std::make_unique<HongHeCase>(o);
  std::string actuation = name.substr(std::string("figure8_").size());
  if (is_quasi_steady(name)) actuation.resize(actuation.size() - std::string(kQuasiSteadySuffix).size());
  return std::make_unique<Figure8Case>(actuation, is_quasi_steady(name) ? "quasi_steady" : "blade_resolved");
}

// The timed loops. Kept free of anything but the stepping itself. Returns the number of
// steps whose collision detection the contact gate skipped.
__attribute__((noinline)) long step_mode(BenchCase& c, int mode, long n) {
  Simulation& s = c.sim();
  long skipped = 0;
  switch (static_cast<Mode>(mode)) {
    case Mode::kEffects:
      for (long k = 0; k < n; ++k) { c.step_effects(); skipped += s.collision_skipped(); }
      break;
    case Mode::kEffectsOff:
      for (long k = 0; k < n; ++k) { s.step(); skipped += s.collision_skipped(); }
      break;
    case Mode::kBare: {
      const mjModel* m = s.model();
      mjData* d = s.data();
      for (long k = 0; k < n; ++k) mj_step(m, d);
      check_mujoco_warnings(d, s.name());
      break;
    }
  }
  return skipped;
}

// What the next step depends on - MuJoCo 3's mjSTATE_INTEGRATION, for 2.2.2 (whose
// eq_active lives in mjModel): time, qpos, qvel, act, qacc_warmstart, ctrl, qfrc_applied,
// xfrc_applied, mocap pose, userdata (hongsim's effect state and inputs) and sensordata
// (the accelerometer holds between IMU ticks). Switching the
// modes with it instead of three more mjData keeps the bench's memory that of one
// simulation: each mjData carries ~14 MB of stack and buffer, which mj_copyData touches.
class IntegrationState {
 public:
  void save(const mjModel* m, mjData* d) {
    buf_.resize(size(m));
    double* p = buf_.data();
    *p++ = d->time;
    for (const Field& f : fields(m)) p = std::copy(f.get(d), f.get(d) + f.n, p);
  }
  void restore(const mjModel* m, mjData* d) const {
    const double* p = buf_.data();
    d->time = *p++;
    for (const Field& f : fields(m)) {
      std::copy(p, p + f.n, f.get(d));
      p += f.n;
    }
  }
  // No motor torque and no applied force (the inputs the effects write).
  void zero_inputs(const mjModel* m) {
    double* p = buf_.data() + 1;
    for (const Field& f : fields(m)) {
      if (f.input) std::fill(p, p + f.n, 0.0);
      p += f.n;
    }
  }

 private:
  struct Field {
    double* (*get)(mjData*);
    int n;
    bool input;
  };
  static std::array<Field, 11> fields(const mjModel* m) {
    return {{{[](mjData* d) { return d->qpos; }, m->nq, false},
             {[](mjData* d) { return d->qvel; }, m->nv, false},
             {[](mjData* d) { return d->act; }, m->na, false},
             {[](mjData* d) { return d->qacc_warmstart; }, m->nv, false},
             {[](mjData* d) { return d->ctrl; }, m->nu, true},
             {[](mjData* d) { return d->qfrc_applied; }, m->nv, true},
             {[](mjData* d) { return d->xfrc_applied; }, 6 * m->nbody, true},
             {[](mjData* d) { return d->mocap_pos; }, 3 * m->nmocap, false},
             {[](mjData* d) { return d->mocap_quat; }, 4 * m->nmocap, false},
             {[](mjData* d) { return d->userdata; }, m->nuserdata, false},
             // The accelerometer holds its value between IMU ticks (Simulation::set_acc_sensor_rate).
             {[](mjData* d) { return d->sensordata; }, m->nsensordata, false}}};
  }
  static std::size_t size(const mjModel* m) {
    std::size_t n = 1;
    for (const Field& f : fields(m)) n += f.n;
    return n;
  }
  std::vector<double> buf_;
};

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

BenchResult bench_model(const std::string& model_name, const BenchOptions& o) {
  std::unique_ptr<BenchCase> bc = make_case(model_name, o);
  Simulation& s = bc->sim();
  s.set_contact_gating(o.contact_gating);
  const mjModel* m = s.model();
  const double dt = m->opt.timestep;

  // Settle with effects on (rotor speed, inflow, motor current reach their steady state).
  s.set_effects_on(true);
  step_mode(*bc, 0, std::lround(bc->settle_s(o) / dt));

  // One saved state per mode, all starting from the settled state.
  // effects_off and bare: the rotors keep the settled spin and coast; no motor torque
  // (ctrl) and no aerodynamic force (xfrc_applied) is left over from the effects.
  IntegrationState state[kModes];
  for (int mode = 0; mode < kModes; ++mode) {
    state[mode].save(m, s.data());
    if (mode != static_cast<int>(Mode::kEffects)) state[mode].zero_inputs(m);
  }
  const long replay = bc->reference_replay_steps();
  struct Chunk { double wall_s, cpu_s; long skipped; };
  auto run_chunk = [&](int mode, long n) {
    const bool replaying = replay > 0 && mode != static_cast<int>(Mode::kEffects);
    s.set_effects_on(mode != static_cast<int>(Mode::kEffectsOff));
    Chunk c{0, 0, 0};
    for (long done = 0; done < n;) {
      const long k = replaying ? std::min(replay, n - done) : n;
      state[mode].restore(m, s.data());
      const double c0 = thread_cpu_s();
      const auto t0 = Clock::now();
      c.skipped += step_mode(*bc, mode, k);
      c.wall_s += seconds_since(t0);
      c.cpu_s += thread_cpu_s() - c0;
      if (!replaying) state[mode].save(m, s.data());
      done += k;
    }
    return c;
  };

  BenchResult r;
  r.name = bc->name();
  r.mjcf = bc->mjcf();
  r.driver = bc->driver();
  r.dt = dt;
  BenchModeResult* res[kModes] = {&r.effects, &r.effects_off, &r.bare};
  auto account = [&](int mode, long n, const Chunk& c) {
    BenchModeResult& mr = *res[mode];
    mr.wall_s += c.wall_s;
    mr.cpu_s += c.cpu_s;
    mr.steps += n;
    mr.collision_skipped += c.skipped;
    const double us = 1e6 * c.wall_s / n;
    mr.best_chunk_us = mr.best_chunk_us > 0 ? std::min(mr.best_chunk_us, us) : us;
  };

  if (o.steps > 0) {
    for (int mode = 0; mode < kModes; ++mode)
      if (o.run_mode[mode]) account(mode, o.steps, run_chunk(mode, o.steps));
  } else {
    // Warm up (caches, branch predictors, CPU clock) and size the chunks.
    long chunk_steps[kModes] = {0, 0, 0};
    for (int mode = 0; mode < kModes; ++mode) {
      if (!o.run_mode[mode]) continue;
      long n = 0;
      double wall = 0;
      while (wall < 0.1) { wall += run_chunk(mode, 500).wall_s; n += 500; }
      chunk_steps[mode] = std::max(500L, std::lround(o.chunk_s * n / wall));
    }
    for (bool more = true; more;) {
      more = false;
      for (int mode = 0; mode < kModes; ++mode) {
        if (!o.run_mode[mode] || res[mode]->wall_s >= o.seconds) continue;
        account(mode, chunk_steps[mode], run_chunk(mode, chunk_steps[mode]));
        more = more || res[mode]->wall_s < o.seconds;
      }
    }
  }
  for (int mode = 0; mode < kModes; ++mode) res[mode]->sim_s = res[mode]->steps * dt;

  // Structure of the effects-mode state (the derived quantities of its last step).
  if (o.run_mode[0]) {
    state[0].restore(m, s.data());
    bc->step_effects();
  }
  r.ngeom = m->ngeom;
  for (int g = 0; g < m->ngeom; ++g) r.ngeom_collidable += (m->geom_contype[g] || m->geom_conaffinity[g]) ? 1 : 0;
  r.nbody = m->nbody;
  r.nv = m->nv;
  r.nefc = s.data()->nefc;
  r.ncon = s.data()->ncon;
  for (int i = 0; i < s.n_rotors(); ++i) {
    r.rotor_speed_rad_s.push_back(s.data()->qvel[s.rotor_aero().rotors()[i].spin_dof]);
    r.rotor_thrust_n.push_back(s.rotor_aero().telemetry(s.data(), i)[RotorAeroTelemetry::kThrust]);
  }
  r.collision_skipped_fraction = r.effects.steps ? double(r.effects.collision_skipped) / r.effects.steps : 0;
  r.peak_rss_mb = peak_rss_mb();
  return r;
}

}  // namespace

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;  // Linux: kilobytes
}

std::vector<BenchResult> run_bench(const BenchOptions& o) {
  if (!(o.seconds > 0) && o.steps <= 0) throw std::runtime_error("bench: --seconds must be > 0");
  for (const std::string& name : o.models) check_known(name);
  std::vector<BenchResult> out;
  const double baseline = peak_rss_mb();
  for (const std::string& name : o.models) {
    if (!o.quiet) std::fprintf(stderr, "bench: %s ...\n", name.c_str());
    out.push_back(bench_model(name, o));
    out.back().process_baseline_rss_mb = baseline;
  }
  return out;
}

void print_bench_table(const std::vector<BenchResult>& results) {
  std::printf("%-24s %-8s %-12s %9s %9s %9s %9s %11s %8s %8s\n", "model", "dt_s", "mode", "steps",
              "us/step", "best_us", "cpu_us", "steps/s", "RTF", "ratio");
  for (const BenchResult& r : results) {
    const BenchModeResult* modes[kModes] = {&r.effects, &r.effects_off, &r.bare};
    for (int mode = 0; mode < kModes; ++mode) {
      const BenchModeResult& mr = *modes[mode];
      if (mr.steps == 0) continue;
      std::printf("%-24s %-8.1e %-12s %9ld %9.3f %9.3f %9.3f %11.0f %8.2f %8.3f\n", r.name.c_str(), r.dt,
                  mode_name(mode), mr.steps, mr.us_per_step(), mr.best_chunk_us,
                  1e6 * mr.cpu_s / mr.steps, mr.steps_per_s(), mr.rtf(),
                  r.bare.steps ? mr.us_per_step() / r.bare.us_per_step() : 0.0);
    }
    std::printf("%-24s peak RSS %.1f MB; ngeom %d (%d collidable), nbody %d, nv %d, nefc %d, ncon %d; "
                "collision skipped on %.1f %% of steps\n",
                r.name.c_str(), r.peak_rss_mb, r.ngeom, r.ngeom_collidable, r.nbody, r.nv, r.nefc,
                r.ncon, 100 * r.collision_skipped_fraction);
  }
  for (const BenchResult& r : results) {
    const BenchResult* blade = is_quasi_steady(r.name) ? blade_resolved_row(results, r.name) : nullptr;
    if (blade && r.effects.steps)
      std::printf("%s target (issue 15): RTF %.1f = %.1fx %s's (>= %.0f: %s); thread CPU per simulated second "
                  "%.1fx less\n",
                  r.name.c_str(), r.effects.rtf(), r.effects.rtf() / blade->effects.rtf(), blade->name.c_str(),
                  kQuasiSteadyRtfRatioMin, r.effects.rtf() / blade->effects.rtf() >= kQuasiSteadyRtfRatioMin ? "yes" : "NO",
                  (blade->effects.cpu_s / blade->effects.sim_s) / (r.effects.cpu_s / r.effects.sim_s));
  }
  for (const BenchResult& r : results)
    if (r.name.rfind("figure8_", 0) == 0 && !is_quasi_steady(r.name) && r.effects.steps && r.bare.steps)
      std::printf("%s targets (issue 3): RTF %.2f (>= 8: %s), overhead %.3f (<= 1.5: %s)\n", r.name.c_str(),
                  r.effects.rtf(), r.effects.rtf() >= 8 ? "yes" : "NO", r.overhead_ratio(),
                  r.overhead_ratio() <= 1.5 ? "yes" : "NO");
  for (const BenchResult& r : results)
    if (r.name == "hong_he" && r.effects.steps && r.bare.steps)
      std::printf("hong_he targets (issue 2): RTF %.2f (>= 10: %s), overhead %.3f (<= 1.5: %s), peak RSS %.1f MB "
                  "(< 100: %s; %.1f MB before any model was loaded)\n",
                  r.effects.rtf(), r.effects.rtf() >= 10 ? "yes" : "NO", r.overhead_ratio(),
                  r.overhead_ratio() <= 1.5 ? "yes" : "NO", r.peak_rss_mb, r.peak_rss_mb < 100 ? "yes" : "NO",
                  r.process_baseline_rss_mb);
}

void write_bench_json(const std::vector<BenchResult>& results, const BenchOptions& o,
                      const std::filesystem::path& path, const nlohmann::json& render) {
  nlohmann::json models = nlohmann::json::array();
  for (const BenchResult& r : results) {
    nlohmann::json j;
    j["name"] = r.name;
    j["dt"] = r.dt;
    j["steps_per_s"] = r.effects.steps_per_s();
    j["rtf"] = r.effects.rtf();
    j["bare_rtf"] = r.bare.rtf();
    j["overhead_ratio"] = r.overhead_ratio();
    j["peak_rss_mb"] = r.peak_rss_mb;
    j["effects_off_rtf"] = r.effects_off.rtf();
    j["bare_steps_per_s"] = r.bare.steps_per_s();
    nlohmann::json modes;
    const BenchModeResult* mr[kModes] = {&r.effects, &r.effects_off, &r.bare};
    for (int mode = 0; mode < kModes; ++mode)
      modes[mode_name(mode)] = {{"steps", mr[mode]->steps},
                                {"wall_s", mr[mode]->wall_s},
                                {"sim_s", mr[mode]->sim_s},
                                {"us_per_step", mr[mode]->us_per_step()},
                                {"best_chunk_us_per_step", mr[mode]->best_chunk_us},
                                {"cpu_s", mr[mode]->cpu_s},
                                {"rtf", mr[mode]->rtf()}};
    j["modes"] = modes;
    j["notes"] = {{"mjcf", r.mjcf},
                  {"driver", r.driver},
                  {"ngeom", r.ngeom},
                  {"ngeom_collidable", r.ngeom_collidable},
                  {"nbody", r.nbody},
                  {"nv", r.nv},
                  {"nefc", r.nefc},
                  {"ncon", r.ncon},
                  {"collision_skipped_fraction", r.collision_skipped_fraction},
                  {"rotor_speed_rad_s", r.rotor_speed_rad_s},
                  {"rotor_thrust_n", r.rotor_thrust_n},
                  {"peak_rss", "process peak (getrusage ru_maxrss) after this model's runs; "
                               "models run in the listed order"}};
    if (const BenchResult* blade = is_quasi_steady(r.name) ? blade_resolved_row(results, r.name) : nullptr) {
      const double ratio = r.effects.rtf() / blade->effects.rtf();
      j["targets"] = {{"against", blade->name},
                      {"rtf_ratio", ratio},
                      {"cpu_ratio", (blade->effects.cpu_s / blade->effects.sim_s) / (r.effects.cpu_s / r.effects.sim_s)},
                      {"rtf_ratio_min", kQuasiSteadyRtfRatioMin},
                      {"met", ratio >= kQuasiSteadyRtfRatioMin}};
    } else if (r.name.rfind("figure8_", 0) == 0 && !is_quasi_steady(r.name))
      j["targets"] = {{"rtf_min", 8.0},
                      {"overhead_ratio_max", 1.5},
                      {"met", r.effects.rtf() >= 8.0 && r.overhead_ratio() <= 1.5}};
    if (r.name == "hong_he")
      j["targets"] = {{"rtf_min", 10.0},
                      {"overhead_ratio_max", 1.5},
                      {"peak_rss_mb_max", 100.0},
                      {"met", r.effects.rtf() >= 10.0 && r.overhead_ratio() <= 1.5 && r.peak_rss_mb < 100.0}};
    models.push_back(j);
  }
  nlohmann::json doc;
  doc["models"] = models;
  doc["process_baseline_rss_mb"] = results.empty() ? 0.0 : results.front().process_baseline_rss_mb;
  doc["options"] = {{"seconds_per_mode", o.seconds},
                    {"fixed_steps", o.steps},
                    {"chunk_s", o.chunk_s},
                    {"throttle", o.throttle},
                    {"stand_amplitude", o.stand_amplitude},
                    {"settle_s", o.settle_s},
                    {"contact_gating", o.contact_gating},
                    {"threads", 1}};
  doc["definitions"] = {
      {"rtf", "simulated time / wall time, effects mode (all effects on, host running)"},
      {"bare_rtf", "same model and warm state stepped with plain mj_step"},
      {"effects_off_rtf", "hongsim Simulation::step with set_effects_on(false)"},
      {"overhead_ratio", "wall time per step, effects / bare"}};
  doc["build"] = {{"version", HONGSIM_VERSION}, {"mujoco", mj_versionString()}};
  if (!render.is_null()) doc["render"] = render;
  io::write_json(path, doc);
}

}  // namespace hongsim
