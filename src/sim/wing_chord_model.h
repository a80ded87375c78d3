#pragma once
// A main wing of another chord (library entry wing_chord, issue 14 case B). The chord is an
// estimate from photographs (mjcf/hong_he.xml), and the aerodynamics are checked against the
// airframe's geoms (physics/wing_aero.h), so another chord is a model variant generated from
// the same MJCF rather than an overlay of one number:
//   - the main_wing geom keeps its leading edge and mass and takes the chord;
//   - the elevons (hinged at the trailing edge) and their servos (3 cm ahead of the hinge)
//     move with the trailing edge;
//   - the battery slides to keep the centre of mass on the body origin, as the real aircraft
//     is balanced (its pack is the trim);
//   - the wing's and the elevons' aspect ratios scale as span / chord.
// Mass, span and every polar value are unchanged.
// Elevons of another chord (gap-eval's out-of-library case, an elevon cut down): each elevon
// geom keeps its hinge line and takes the chord, its mass scales with the chord (a plate), and
// the battery slides to keep the centre of mass. The aspect ratios are the wing's (the elevons
// are its trailing-edge flaps) and stay.
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "sim/mjcf_document.h"

namespace hongsim {

// The chord the airframe's geoms give (main_wing's), NaN for a model without a main wing.
double geometric_wing_chord(const mjModel* m);

// True if `m`'s wing_aero.wing.chord (after overlays) differs from its geoms' chord.
bool wants_wing_chord_variant(const mjModel* m);

// Edits `doc`, the MJCF `m` was compiled from, to `m`'s wing_aero.wing.chord. Throws naming
// `where` on a model without the geoms it moves or without explicit masses on them.
void set_wing_chord(mjcf::Document& doc, const mjModel* m, const std::string& where);

// The elevons' chord the geoms give (elevon1_geom's), NaN for a model without elevons.
double geometric_elevon_chord(const mjModel* m);

// True if `m`'s wing_aero.elevon.chord (after overlays) differs from its geoms' chord.
bool wants_elevon_chord_variant(const mjModel* m);

// Edits `doc`, the MJCF `m` was compiled from, to `m`'s wing_aero.elevon.chord.
void set_elevon_chord(mjcf::Document& doc, const mjModel* m, const std::string& where);

// Either chord differs from the geoms.
bool wants_planform_variant(const mjModel* m);

// The chord edits `m` asks for; returns what changed, for the generated model's comment.
std::vector<std::string> set_planform(mjcf::Document& doc, const mjModel* m, const std::string& where);

}  // namespace hongsim
