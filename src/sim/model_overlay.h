#pragma once
// Model overlays (DESIGN §7): named effects with parameters over the MJCF defaults,
//   effects: { elevon_ground_effect: { enabled: true, k: 0.6, h0: 0.15 } }
// Any number of overlays apply in order; each value is validated like the MJCF itself.
#include <mujoco/mujoco.h>

#include <filesystem>
#include <map>
#include <string>

namespace hongsim {

using EffectOverlay = std::map<std::string, std::map<std::string, double>>;

// Applies an overlay; `source` names it in errors ("overlay.yaml", "scenario effects").
void apply_overlay(mjModel* m, const EffectOverlay& overlay, const std::string& source);
void apply_overlay_file(mjModel* m, const std::filesystem::path& file);
EffectOverlay read_overlay_file(const std::filesystem::path& file);

}  // namespace hongsim
