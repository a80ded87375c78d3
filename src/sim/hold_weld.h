#pragma once
// The disabled weld "hold" of hong_he.xml holds the airframe at a chosen pose (benchmarks,
// equivalence tests, rotor spin-up before a flight starts in the air).
#include <mujoco/mujoco.h>

namespace hongsim {

// Places the airframe at p_W with orientation q_WB (w,x,y,z), at rest, and activates the
// weld there. In MuJoCo 2.2.2 eq_active lives in mjModel.
void hold_airframe(mjModel* m, mjData* d, const double p_W[3], const double q_WB[4]);
// Moves the weld's target to p_W, q_WB without touching the state: with the weld active
// the airframe is pulled there (scripted motion for renders and tests). Does not activate
// the weld.
void set_hold_target(mjModel* m, const double p_W[3], const double q_WB[4]);
void release_airframe(mjModel* m);

}  // namespace hongsim
