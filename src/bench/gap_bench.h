#pragma once
// The gap row of `hongsim bench`: the gap workflow's unit of work is a replay of the measured
// experiment (one per fitted component of every library entry, plus the noise floor and the
// fit), so its cost is a replay's wall time per simulated second, measured here on the
// identification flight, with bare mj_step on the same aircraft timed in the same run.
#include <nlohmann/json.hpp>

namespace hongsim {

// `flight_s`: flight time of the replay (the pre-roll before it is simulated too).
nlohmann::json bench_gap(double flight_s, int threads);

}  // namespace hongsim
