#pragma once
// The paper row of `hongsim bench` (issue 15 §3): the whole paper suite's wall time at each
// rotor fidelity, blade-resolved then quasi-steady, on two threads, in the same run.
#include <nlohmann/json.hpp>

namespace hongsim {

nlohmann::json bench_paper(int threads);

}  // namespace hongsim
