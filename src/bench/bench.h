#pragma once
#include <nlohmann/json.hpp>
// `hongsim bench`: wall-clock cost of a physics step, single thread, on this machine.
//
// For each model three stepping modes run from one warm state, in the same process:
//   effects      hongsim's full step (mj_step1 -> effects -> mj_step2), plus the model's host
//                (the stand: encoder, angle estimator and cyclic law at 1 kHz);
//   effects_off  the same Simulation with set_effects_on(false): MuJoCo + hongsim's stepping
//                machinery (contact gating, warning checks) without any effect;
//   bare         plain mj_step(m, d) on the same model and the same warm state.
// RTF = simulated time / wall time; overhead_ratio = time per step (effects) / (bare).
// The modes alternate in short chunks (default 0.2 s of wall time each) so a disturbance
// from other processes on the machine hits all of them alike; each mode resumes its own
// state (mj_copyData) at the start of its next chunk.
#include <filesystem>
#include <string>
#include <vector>

namespace hongsim {

struct BenchOptions {
  std::vector<std::string> models = {"stand", "hong_he", "figure8_sea", "figure8_sea_quasi_steady"};
  double seconds = 3.0;          // wall time per mode and model
  long steps = 0;                // > 0: exactly this many timed steps per mode, one chunk
                                 // (repeatable runs under callgrind); seconds is ignored
  double chunk_s = 0.2;          // wall time of one chunk
  double throttle = 0.56;        // hover throttle C (docs/calibration.md: 11.0 N per rotor)
  double stand_amplitude = 0.05; // cyclic amplitude A on the stand
  double settle_s = 0.3;         // simulated settling with effects on before measuring
  bool run_mode[3] = {true, true, true};  // effects, effects_off, bare (--modes)
  bool contact_gating = true;    // Simulation's contact gating (sim/contact_gate.h)
  bool quiet = false;
};

struct BenchModeResult {
  long steps = 0;
  long collision_skipped = 0;    // steps whose mj_collision the contact gate skipped
  double wall_s = 0;
  double sim_s = 0;
  double cpu_s = 0;              // thread CPU time (less sensitive to a busy machine)
  double best_chunk_us = 0;      // fastest chunk, microseconds per step
  double steps_per_s() const { return wall_s > 0 ? steps / wall_s : 0; }
  double us_per_step() const { return steps > 0 ? 1e6 * wall_s / steps : 0; }
  double rtf() const { return wall_s > 0 ? sim_s / wall_s : 0; }
};

struct BenchResult {
  std::string name, mjcf, driver;
  double dt = 0;
  BenchModeResult effects, effects_off, bare;
  double peak_rss_mb = 0;        // process peak (getrusage ru_maxrss) after this model ran
  double process_baseline_rss_mb = 0;  // the same before any model was loaded (libraries)
  std::vector<double> rotor_speed_rad_s, rotor_thrust_n;  // effects mode, end of the run
  int ngeom = 0, ngeom_collidable = 0, nbody = 0, nv = 0, nefc = 0, ncon = 0;
  double collision_skipped_fraction = 0;  // effects mode: steps whose collision was gated off
  double overhead_ratio() const {
    return bare.us_per_step() > 0 ? effects.us_per_step() / bare.us_per_step() : 0;
  }
};

std::vector<BenchResult> run_bench(const BenchOptions& options);
void print_bench_table(const std::vector<BenchResult>& results);
// `render`: off-screen render throughput (render/render_bench.h), written as "render".
void write_bench_json(const std::vector<BenchResult>& results, const BenchOptions& options,
                      const std::filesystem::path& path, const nlohmann::json& render = nullptr);

double peak_rss_mb();  // getrusage(RUSAGE_SELF).ru_maxrss in MiB

}  // namespace hongsim
