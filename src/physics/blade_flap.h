#pragma once
// Flap-compliant blades (named effect "blade_flap", issue 13 §4). Real 15-inch carbon blades
// bend out of the disc plane; hongsim's blades are rigid unless blade_flap.enabled = 1. The
// compliance is an equivalent flap hinge at the blade root, outboard of the skewed lead-lag
// hinge: a hinge joint rotor{i}_blade{k}_flap about the blade's chordwise axis (blade y) with
// a spring and a damper. A joint changes the model's structure, so the flap model is a variant
// generated from the same MJCF (sim/blade_flap_model.h) when the switch is on. This file writes
// blade_flap.stiffness_nm_rad / .damping_nms_rad into those joints at Simulation construction,
// so overlays of the two values act as for any effect, and refuses a switch an overlay turned
// without the joints (or the joints without the switch).
//
// The estimate (mjcf/rotor.xml): a solid carbon section of the bundled planform (chord 32 mm,
// 2-4 mm thick at the root, E ~ 70 GPa) under the hover load (5.5 N spread over 0.15 m) bends
// by a root angle of 0.2-1.7 deg: an equivalent root stiffness of 25-200 N m/rad, 50 taken.
// Damping: 2 % of critical for the blade's flap inertia about the root (8.2e-5 kg m^2).
#include <mujoco/mujoco.h>

namespace hongsim {

// Throws std::runtime_error if the switch and the model's joints disagree. Returns the number
// of flap joints set.
int apply_blade_flap(mjModel* m);

// The flap joint of blade k (0, 1) of rotor `index` (1-based), or -1.
int blade_flap_joint(const mjModel* m, int rotor_index, int blade);

}  // namespace hongsim
