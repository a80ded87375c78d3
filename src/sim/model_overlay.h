#pragma once
// Model overlays (DESIGN §7): named effects with parameters over the MJCF defaults,
//   effects: { elevon_ground_effect: { enabled: true, k: 0.6, h0: 0.15 },
//              com_offset: { offset_B_m: [0.004, 0, 0] } }
// Any number of overlays apply in order; each value is validated like the MJCF itself.
// A parameter holds one value or a list (vector parameters such as com_offset.offset_B_m).
#include <mujoco/mujoco.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hongsim {

using EffectOverlay = std::map<std::string, std::map<std::string, std::vector<double>>>;

// Applies an overlay; `source` names it in errors ("overlay.yaml", "scenario effects").
void apply_overlay(mjModel* m, const EffectOverlay& overlay, const std::string& source);
void apply_overlay_file(mjModel* m, const std::filesystem::path& file);
EffectOverlay read_overlay_file(const std::filesystem::path& file);
// Writes `overlay` as YAML (atomically), with `comment` lines (each prefixed "# ") on top.
void write_overlay_file(const std::filesystem::path& file, const EffectOverlay& overlay,
                        const std::string& comment = "");

// One parameter's value in YAML: a number, true/false, or a list of numbers. `where` names
// the value in the error ("file:12: com_offset.offset_B_m").
std::vector<double> overlay_values(const YAML::Node& n, const std::string& where);

// "effect.param" -> {effect, param} (the parameter part may hold dots: wing_aero.wing.chord).
std::pair<std::string, std::string> split_param_name(const std::string& name);

}  // namespace hongsim
