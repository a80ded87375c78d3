#pragma once
// The flap-compliant variant of a model (physics/blade_flap.h), generated from the same MJCF:
// every rotor{i}_blade{k} body gets a hinge rotor{i}_blade{k}_flap about its chordwise axis,
// after its lead-lag hinge, with the spring and damper of blade_flap.*; the keyframes get a 0
// for it; blade_flap.enabled is set to 1.
#include <filesystem>
#include <functional>
#include <string>

#include "sim/model.h"

namespace hongsim {

std::string blade_flap_mjcf(const std::filesystem::path& mjcf);
ModelPtr load_blade_flap_model(const std::filesystem::path& mjcf);

// `mjcf` loaded and `apply_overlays` applied to it; if that asks for flap-compliant blades
// (blade_flap.enabled = 1, in the MJCF or from an overlay), the flap variant is loaded
// instead and the overlays applied to it.
ModelPtr load_model_with_overlays(const std::filesystem::path& mjcf, const std::function<void(mjModel*)>& apply_overlays);

}  // namespace hongsim
