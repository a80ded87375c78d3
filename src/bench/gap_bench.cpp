#include "bench/gap_bench.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <vector>
#include <string>
#include <unistd.h>

#include "gap/effect_library.h"
#include "gap/replay.h"
#include "gap/scan_plan.h"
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
  // Sensitivity replays as `gap` flies them (gap/scan_plan.h): a scalar entry's range ends, its
  // points next to the baseline and coarse scan, the fine scans of the kFineScans entries with the
  // most points (an upper bound: entries whose ends do not move the model are not scanned further,
  // nor the sides where nothing improves); a vector entry a secant to each side per component.
  int components = 0, probes = 0;
  std::vector<int> fine_points;
  for (const auto& e : lib.entries) {
    components += e.fitted_size();
    if (e.fitted_size() != 1) {
      probes += 2 * e.fitted_size();
      continue;
    }
    for (const auto& p : e.parameters)
      for (int c : p.fitted_components()) {
        const gap::ScanPlan plan = gap::scan_plan(p.lo, p.hi, p.absent.at(c), gap::kScanIntervals);
        probes += static_cast<int>(plan.ends.size() + plan.nearest.size() + plan.coarse.size());
        fine_points.push_back(static_cast<int>(plan.fine.size()));
      }
  }
  std::sort(fine_points.rbegin(), fine_points.rend());
  for (std::size_t i = 0; i < fine_points.size() && i < gap::kFineScans; ++i) probes += fine_points[i];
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
