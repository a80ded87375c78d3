#include "gap/replay.h"

#include "sim/runner.h"

namespace hongsim::gap {

EffectOverlay merge_overlays(const EffectOverlay& base, const EffectOverlay& top) {
  EffectOverlay out = base;
  for (const auto& [effect, params] : top)
    for (const auto& [key, values] : params) out[effect][key] = values;
  return out;
}

io::FlightLog replay(const Scenario& scenario, const EffectOverlay& extra, std::uint64_t seed,
                     const std::filesystem::path& work_dir, const MeasurementNoise& noise) {
  Scenario s = scenario;
  s.effects = merge_overlays(s.effects, extra);
  RunOptions o;
  o.out_dir = work_dir;
  o.seed = seed;
  o.quiet = true;
  o.plots = false;
  struct Cleanup {
    std::filesystem::path dir;
    ~Cleanup() { std::error_code ec; std::filesystem::remove_all(dir, ec); }
  } cleanup{work_dir};
  const RunResult r = run_scenario(s, o);
  return measure(io::read_flight_log(r.log_csv), noise, seed);
}

}  // namespace hongsim::gap
