#pragma once
// The sweep row of `hongsim bench` (issue 15 §3): the local backend's throughput on the
// example spec (scenarios/sweeps/hover_mass_wind.yaml: 12 flights of the blade-resolved SEA
// hover) with one worker and with two, one after the other in the same run; scaling =
// throughput(2) / throughput(1), >= 1.8 on two cores.
#include <filesystem>

#include <nlohmann/json.hpp>

namespace hongsim {

nlohmann::json bench_sweep(const std::filesystem::path& executable);

}  // namespace hongsim
