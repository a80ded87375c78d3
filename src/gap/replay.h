#pragma once
// The model's side of a comparison: the measured experiment flown again in the simulator, closed
// loop (output error), with a model overlay on top of the scenario's own, and logged as the
// real aircraft would have logged it (gap/measurement.h). Each replay owns its simulation, so
// replays run in parallel and a replay's result depends only on its inputs.
#include <cstdint>
#include <filesystem>

#include "gap/measurement.h"
#include "io/flight_log.h"
#include "sim/model_overlay.h"
#include "sim/scenario.h"

namespace hongsim::gap {

// `extra` wins over the scenario's inline effects. `work_dir` receives the run's files while
// it runs and is removed afterwards. Throws std::runtime_error if the flight diverges.
io::FlightLog replay(const Scenario& scenario, const EffectOverlay& extra, std::uint64_t seed,
                     const std::filesystem::path& work_dir, const MeasurementNoise& noise = {});

// Later overlays win, parameter by parameter.
EffectOverlay merge_overlays(const EffectOverlay& base, const EffectOverlay& top);

}  // namespace hongsim::gap
