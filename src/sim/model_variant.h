#pragma once
// A model and its overlays, where an overlay may ask for a different structure. Most overlay
// values are written into the compiled mjModel; two change joints or geoms, so for them the
// model is regenerated from its MJCF (sim/mjcf_document.h) and the overlays applied again:
//   - flap-compliant blades, blade_flap.enabled = 1 (sim/blade_flap_model.h);
//   - a main wing of another chord, wing_aero.wing.chord (sim/wing_chord_model.h).
#include <filesystem>
#include <functional>

#include "sim/model.h"

namespace hongsim {

// `mjcf` loaded and `apply_overlays` applied to it, or, if the overlaid model asks for one of
// the structural changes above, the variant with them, overlays applied.
ModelPtr load_model_with_overlays(const std::filesystem::path& mjcf, const std::function<void(mjModel*)>& apply_overlays);

}  // namespace hongsim
