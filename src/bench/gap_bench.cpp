#include "bench/gap_bench.h"

#include <chrono>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "gap/effect_library.h"
#include "gap/replay.h"
#include "sim/model.h"
#include "sim/scenario.h"

namespace hongsim {

nlohmann::json bench_gap(double flight_s, int threads) {
  const auto scenario_file = std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "gap" / "ident_hover_sea.yaml";
  const Scenario s = load_scenario(scenario_file, {"duration=" + std::to_string(flight_s)});
  const auto work = std::filesystem::temp_directory_path() / ("hongsim_gap_bench_" + std::to_string(getpid()));
  const auto t0 = std::chrono::steady_clock::now();
  const io::FlightLog log = gap::replay(s, {}, 1, work);
  const double replay_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The simulated time of the replay: pre-roll (1.5 s weld + 3 s free hover, sim/flight_rig.h) and flight.
  const double simulated_s = 4.5 + flight_s;
  // Bare mj_step on the same aircraft for the same simulated time, in the same run, without
  // contacts (the replay flies; from the model's initial state the bare aircraft would fall
  // onto the floor and pay for collision detection the replay's contact gating skips).
  ModelPtr m = load_model(s.model);
  m->opt.disableflags |= mjDSBL_CONTACT;
  DataPtr d(mj_makeData(m.get()));
  const long steps = std::lround(simulated_s / m->opt.timestep);
  const auto t1 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) mj_step(m.get(), d.get());
  const double bare_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  const gap::EffectLibrary lib = gap::load_library(gap::bundled_library_path());
  // Sensitivity replays per entry as `gap` runs them: a scalar entry's range is scanned at 5-6
  // points (5 counted), a vector entry gets a secant to each side per component.
  int components = 0, probes = 0;
  for (const auto& e : lib.entries) {
    components += e.fitted_size();
    probes += e.fitted_size() == 1 ? 5 : 2 * e.fitted_size();
  }
  const double per_sim_s = replay_s / flight_s;  // a replay's wall time per second of measured flight
  return {{"scenario", scenario_file.string()},
          {"flight_s", flight_s},
          {"simulated_s", simulated_s},
          {"rows", log.rows()},
          {"replay_wall_s", replay_s},
          {"replay_rtf", simulated_s / replay_s},
          {"bare_mj_step_rtf", simulated_s / bare_s},
          {"ratio_to_bare", replay_s / bare_s},
          {"library_entries", lib.entries.size()},
          {"library_components", components},
          {"sensitivity_replays", probes},
          {"threads", threads},
          // The sensitivities' cost, spread over the threads (the fit adds a few replays per named entry).
          {"s_per_entry_per_simulated_s", per_sim_s * probes / lib.entries.size() / threads}};
}

}  // namespace hongsim
