#pragma once
// Effect "propwash": the momentum-theory slipstream of each rotor, added to the local flow of
// the wing strips (wing_aero) whose points lie in it.
//
// Axial velocity increment at distance s behind the disc (along -thrust), contraction_model 1:
//     dv(s) = v_i (1 + s / sqrt(R^2 + s^2))
// the on-axis induced velocity of a uniformly loaded actuator disc with a cylindrical vortex
// wake (the classic slipstream development law; McCormick 1967, Aerodynamics of V/STOL
// Flight). It is v_i at the disc and tends to
// the far-wake 2 v_i; the slipstream radius follows from continuity,
//     r(s) = R sqrt((V + v_i) / (V + dv(s))),   V = axial free stream through the disc (>= 0),
// i.e. R/sqrt2 far behind the rotor in hover. Chosen over "fully contracted" (model 2: 2 v_i
// and R/sqrt2 from the disc on, as PX4 SIH) because Hong He's surfaces sit 0.24 R (wing
// leading edge) to 1.7 R (elevon trailing edge) behind the disc, where the law gives
// 1.23 v_i and 1.86 v_i: a fully developed slipstream would overstate the wing's
// dynamic pressure by up to 2.6x. Upstream of the disc (s < 0, the canard) the same law gives
// the inflow (0 far ahead, v_i at the disc) over the capture tube; it is faded out between
// s = -upstream_extent R / 2 and -upstream_extent R.
// v_i is the rotor's own induced velocity state after ground effect (blade_element telemetry),
// so the slipstream follows thrust changes with the inflow dynamics.
//
// Edge: the tube's boundary is a mixing layer; the fraction of a strip inside it is the
// exact integral, along the strip's span, of a radial profile ramping linearly from 1 to 0
// over the width delta(s) = edge_width_ratio R + edge_growth max(s, 0) (vorticity-thickness
// growth 0.18 per unit length for a jet into still air, Brown & Roshko 1974).
//
// Swirl (factor `swirl`, 0 = none): behind the disc the slipstream turns with the rotor. With
// the blade circulation growing linearly with radius (helical-pitch blades at roughly
// constant section angle of attack) the swirl is uniform across the disc, and the shaft
// torque fixes it: Q = rho (V + v_i) 2 pi R^3 v_theta / 3, so v_theta = 3 Q / (2 pi rho
// (V + v_i) R^3) (~2 m/s, 13 deg, in hover); downstream r v_theta is kept along the
// contracting streamlines (x R / r(s)), and the swirl falls linearly to 0 inside a core of
// swirl_core_ratio r(s). Strip theory would answer the full swirl with the full 2-D lift of
// each strip, but the load it induces changes sign across the slipstream axis (lobes ~0.7
// chord wide), so its lifting-surface response is ~0.3 of the strip's (lift slope of an AR 0.7
// lobe against AR 4.9): hence the factor `swirl`. It acts on the wing and canard strips;
// the elevons, hinged at the wing's trailing edge, see the flow the wing has straightened
// (Kutta condition), so they get none.
// Wake skew (factor `wake_skew`): a cross flow u_perp at the hub convects the slipstream
// centreline by s u_perp / (V + 1.5 v_i). The component normal to the main wing is excluded:
// the wing splits the slipstream and guides it along its faces.
#include <mujoco/mujoco.h>

namespace hongsim {

struct PropwashParams {
  bool enabled = true;
  int contraction_model = 1;  // 1: development law above, 2: fully contracted from the disc
  double edge_width_ratio = 0.1;
  double edge_growth = 0.18;
  double swirl = 0.3;
  double swirl_core_ratio = 0.2;
  double wake_skew = 1.0;
  double upstream_extent = 1.5;
  double jet_lift_factor = 1.0;  // share of the flow-angle lift on immersed wing/canard strips
  static PropwashParams from_model(const mjModel* m);
};

// One rotor's slipstream in the current step (world frame).
struct SlipstreamTube {
  double hub_W[3];
  double axis_W[3];      // unit, along the thrust; the slipstream flows along -axis_W
  double radius_m;       // rotor radius R
  double v_induced;      // v_i at the disc, m/s (>= 0)
  double v_axial;        // free stream through the disc along -axis_W, m/s (>= 0)
  double skew_W[3];      // centreline drift per metre downstream
  double skew_norm;      // |skew_W|
  double swirl_m_s;      // v_theta at the disc (after the factor `swirl`), about swirl_axis_W
  double swirl_axis_W[3];// unit: the rotor's spin vector direction
};

// Builds the tube: u_W = wind - hub velocity at the hub; wing_normal_W = the main wing's
// normal (x of the airframe), excluded from the skew; spin_sign +1 if the rotor turns
// counter-clockwise about its thrust axis; shaft_torque_nm its magnitude is used.
SlipstreamTube make_slipstream_tube(const PropwashParams& p, const double hub_W[3], const double axis_W[3],
                                    double radius_m, double v_induced, const double u_W[3],
                                    const double wing_normal_W[3], double spin_sign,
                                    double shaft_torque_nm, double rho);

// On-axis laws (also for tests): velocity increment and radius at distance s downstream.
double slipstream_increment(const PropwashParams& p, double v_induced, double radius_m, double s_m);
double slipstream_radius(const PropwashParams& p, double v_induced, double v_axial, double radius_m,
                         double s_m);

struct SlipstreamSample {
  double fraction;  // of the strip's span inside the slipstream, [0, 1]
  double dv_W[3];   // velocity added inside it (axial + swirl), world frame
};

// A strip centred at p_W, spanning `width_m` along the unit vector span_W; with_swirl false
// leaves the swirl out of dv_W.
SlipstreamSample sample_slipstream(const PropwashParams& p, const SlipstreamTube& tube, const double p_W[3],
                                   const double span_W[3], double width_m, bool with_swirl = true);

}  // namespace hongsim
