#pragma once
// Effect "body_aero": the airframe's non-lifting bodies by the cross-flow principle - the
// fuselage pod with the LiDAR in its nose, and the landing gear (struts and feet). Parameters:
// mjcf/airframe_aero.xml. Without it they were drag-free and moment-free (sessions 1-5).
//
// Pod (`body_aero.pod.geoms`, boxes in a row along their longest axis, nose first; its
// aerodynamic length `pod.length` ends where the main wing's strips, which span the pod, take
// it over). Jorgensen's body model (1977, NASA TR R-474), after Allen & Perkins (1951, NACA
// TR 1048), per unit length, with u_a the air speed along the axis (nose to tail), u_n the
// cross flow, alpha = atan2(|u_n|, u_a):
//   potential (slender-body) normal force  dN = rho u_a cos(alpha/2) d(m'_ii u_n,i)/ds,
//     m'_ii = added_mass pi a_i^2 per section and cross-flow axis i (a_i = the section's half
//     width across it); only where the section grows from the nose on: the blunt end at the
//     wing does not recover it (separated base, Jorgensen's S_b), so it is destabilising;
//   viscous cross flow  dN = 1/2 rho |u_n| u_n cd_crossflow w(u_n) ds,  w = projected width;
//   nose face  F = 1/2 rho u_a^2 cd_nose A_nose along the axis (flow from the nose only).
// Gear (`body_aero.gear.geoms`): capsules and cylinders take the cross-flow drag of round
// sections (cd_crossflow, width 2 r), spheres the drag 1/2 rho |u| u cd_sphere pi r^2.
// Air velocity at each segment centre: wind - body point velocity + the rotors' slipstream
// (physics/rotor_slipstreams.h), the immersed fraction weighting it.
// Every geom must belong to body `airframe`. Evaluated at `update_hz`, the wrench held in
// between (as wing_aero). Allocation-free.
#include <mujoco/mujoco.h>

#include <vector>

#include "physics/propwash.h"
#include "sim/effect.h"
#include "sim/state_layout.h"

namespace hongsim {

class RotorAero;

struct BodyAeroTelemetry {
  static constexpr int kForce = 0;   // 3: total force, airframe body frame, N
  static constexpr int kMoment = 3;  // 3: about the airframe body origin, body frame, N m
  static constexpr int kSize = 6;
};

// One piece of a body, in the airframe body frame.
struct CrossFlowSegment {
  double p_B[3];         // centre
  double axis_B[3];      // unit, nose -> tail (the pod) or along the geom (struts)
  double e1_B[3];        // section axes: (e1, e2, axis) right-handed
  double e2_B[3];
  double half_width[2];  // section half extents along e1, e2 (round: both the radius)
  bool round;
  double length_m;
  double cd_crossflow;
  // Growth of the added-mass area (m'/rho, m^2) per section axis where the segment starts
  // (the pod's nose and steps; 0 elsewhere).
  double added_area_growth[2];
  double nose_area;      // face area taking cd_nose (the pod's first segment), m^2
  double cd_nose;
  bool sphere;           // a foot: drag only, radius half_width[0]
  double cd_sphere;
  double span_width;     // extent along body y: the width the slipstream sample integrates over
};

class BodyAero final : public Effect {
 public:
  // `rotors` may be null (no slipstream then).
  BodyAero(const mjModel* m, StateLayout& layout, const RotorAero* rotors);

  std::string_view name() const override { return "body_aero"; }
  void reset(const mjModel* m, mjData* d) const override;
  void step(const mjModel* m, mjData* d, const StepContext& ctx) const override;

  const std::vector<CrossFlowSegment>& segments() const { return segments_; }
  const double* telemetry(const mjData* d) const { return d->userdata + telemetry_offset_; }

  // The force of one segment (world frame) for air velocity u_W relative to it, R_WB the
  // airframe's rotation (row-major): f_W at its centre (cross flow, sphere drag) and
  // f_start_W at its start (the section's growth, the nose face). Exposed for tests.
  void segment_force(const CrossFlowSegment& s, const double R_WB[9], const double u_W[3], double f_W[3],
                     double f_start_W[3]) const;

 private:
  std::vector<CrossFlowSegment> segments_;
  PropwashParams propwash_;
  const RotorAero* rotors_;
  int airframe_body_;
  double rho_;
  bool on_;
  int interval_ = 1;
  int telemetry_offset_, hold_offset_;
};

}  // namespace hongsim
