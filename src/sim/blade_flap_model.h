#pragma once
// The flap-compliant variant of a model (physics/blade_flap.h), generated from the same MJCF:
// every rotor{i}_blade{k} body gets a hinge rotor{i}_blade{k}_flap about its chordwise axis,
// after its lead-lag hinge, with the spring and damper of blade_flap.*; the keyframes get a 0
// for it; blade_flap.enabled is set to 1.
#include <filesystem>
#include <string>

#include "sim/mjcf_document.h"
#include "sim/model.h"

namespace hongsim {

// Edits `doc`, the MJCF `m` was compiled from; stiffness and damping from `m`. Throws
// naming `where` on a model without blades or one that already has flap joints.
void add_blade_flap_joints(mjcf::Document& doc, const mjModel* m, const std::string& where);

std::string blade_flap_mjcf(const std::filesystem::path& mjcf);
ModelPtr load_blade_flap_model(const std::filesystem::path& mjcf);

}  // namespace hongsim
