#pragma once
// The paper suite at both rotor fidelities side by side (DESIGN §10, issue 15 §2): the
// blade-resolved rotor (the jointed hubs) against the quasi_steady one (exactly the mixer's
// model, K_a A at phi - gamma0 with a first-order lag, calibrated on the same stand). Where
// the two fly the same, the mixer's assumptions are all the closed loop needs; where a
// verdict or a metric moves, the hinge dynamics the mixer ignores change the outcome.
#include <filesystem>

#include <nlohmann/json.hpp>

namespace hongsim {

// A metric "moves" when the two fidelities differ by more than this fraction of the
// blade-resolved value (and by more than kFidelityFloor of the metric's unit).
constexpr double kFidelityMoves = 0.25;
constexpr double kFidelityFloor = 0.005;

// From the two runs' paper.json: writes out_dir/fidelity.md and fidelity.json (atomically).
// Returns how many of the paper's comparisons change their verdict between the fidelities.
int write_rotor_fidelity_comparison(const nlohmann::json& blade_resolved, const nlohmann::json& quasi_steady,
                                    const std::filesystem::path& out_dir);

}  // namespace hongsim
