#include "physics/blade_element_rotor.h"

#include <cmath>
#include <stdexcept>

#include "physics/precise_atan2.h"
#include "physics/rotor_ground_effect.h"
#include "sim/params.h"

namespace hongsim {
namespace {

constexpr int kBlades = 2;

// R^T v for a row-major 3x3 R: what mju_mulMatTVec(res, R, v, 3, 3) computes, in its order
// (res = +0, then res_j += R_ij v_i for each non-zero v_i, i = 0, 1, 2), without its
// generic loop and calls (~175 instructions each, 3 per blade per step). Adding R_ij * 0
// instead of skipping it changes nothing for finite R: the sum starts at +0 and is never
// -0, so adding a zero leaves it unchanged. Bit-identical to the MuJoCo call.
inline void rotate_to_frame(double res[3], const double R[9], const double v[3]) {
  for (int j = 0; j < 3; ++j) res[j] = ((0.0 + R[j] * v[0]) + R[3 + j] * v[1]) + R[6 + j] * v[2];
}

// Prandtl tip-loss factor for B blades at radius x = r/R and inflow ratio lambda.
double prandtl_tip_loss(double x, double lambda) {
  const double phi = std::atan2(std::max(lambda, 1e-4), x);
  const double f = 0.5 * kBlades * (1 - x) / (x * std::sin(phi));
  return (2 / M_PI) * std::acos(std::exp(-f));
}

}  // namespace

BladeElementRotor::BladeElementRotor(const mjModel* m, StateLayout& layout)
    : RotorAero(find_rotors(m), param(m, "blade_element.tip_radius")),
      polar_(AirfoilPolarParams::from_model(m, "blade_element")),
      rho_(param(m, "air.density")),
      aero_on_(effect_enabled(m, "blade_element")),
      inflow_on_(effect_enabled(m, "induced_inflow")),
      ground_on_(effect_enabled(m, "rotor_ground_effect")),
      inflow_model_(static_cast<InflowModel>(param(m, "induced_inflow.model"))),
      min_height_ratio_(param(m, "rotor_ground_effect.min_height_ratio")) {
  if (rotors_.empty()) throw std::runtime_error("blade_element: model has no rotor1_hub");
  for (const RotorRef& r : rotors_)
    if (!r.has_blades)
      throw std::runtime_error("blade_element: rotor" + std::to_string(r.index) + " has no blades (a quasi_steady model)");
  const int n = static_cast<int>(param(m, "blade_element.n_elements"));
  const double r0 = param(m, "blade_element.root_radius");
  const double c0 = param(m, "blade_element.chord_root");
  const double c1 = param(m, "blade_element.chord_tip");
  const double pitch = param(m, "blade_element.geometric_pitch");
  const double offset = param(m, "blade_element.collective_offset_deg") * M_PI / 180;
  const double e = rotors_[0].hinge_offset_m;
  if (!(r0 > e && r0 < radius_))
    throw std::runtime_error("blade_element.root_radius must lie between the hinge offset (" +
                             std::to_string(e) + " m) and tip_radius");
  for (const auto& r : rotors_)
    if (std::fabs(r.hinge_offset_m - e) > 1e-9)
      throw std::runtime_error("blade_element: all rotors must share one hinge offset");
  const double dr = (radius_ - r0) / n;
  for (int k = 0; k < n; ++k) {
    const double r = r0 + (k + 0.5) * dr;
    const double chord = c0 + (c1 - c0) * (r - r0) / (radius_ - r0);
    elements_.push_back({r - e, r, chord * dr, std::atan2(pitch, 2 * M_PI * r) + offset});
  }
  lift_factor_.assign(rotors_.size(), 1.0);
  if (has_param(m, "rotor_thrust_loss.fraction")) {
    const std::vector<double> loss = param_vector(m, "rotor_thrust_loss.fraction");
    for (std::size_t i = 0; i < rotors_.size(); ++i) {
      if (i >= loss.size())
        throw std::runtime_error("rotor_thrust_loss.fraction has " + std::to_string(loss.size()) +
                                 " values but the model has " + std::to_string(rotors_.size()) + " rotors");
      lift_factor_[i] = 1.0 - loss[i];
    }
  }
  const bool tip_loss_on = param(m, "blade_element.tip_loss") != 0;
  tip_loss_table_.resize(n * kTipLossSamples);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < kTipLossSamples; ++j)
      tip_loss_table_[k * kTipLossSamples + j] =
          tip_loss_on ? prandtl_tip_loss(elements_[k].r_m / radius_,
                                         kTipLossMaxLambda * j / (kTipLossSamples - 1))
                      : 1.0;
  inflow_offset_ = layout.reserve("induced_inflow", 3 * static_cast<int>(rotors_.size()));
  telemetry_offset_ =
      layout.reserve("blade_element.telemetry", RotorAeroTelemetry::kSize * static_cast<int>(rotors_.size()));
}

double BladeElementRotor::tip_loss(int element, double lambda) const {
  double x = std::fabs(lambda) * (kTipLossSamples - 1) / kTipLossMaxLambda;
  x = std::min(x, kTipLossSamples - 1.001);
  const int j = static_cast<int>(x);
  const double* row = tip_loss_table_.data() + element * kTipLossSamples;
  return row[j] + (x - j) * (row[j + 1] - row[j]);
}

InflowState BladeElementRotor::inflow_state(const mjData* d, int rotor) const {
  const double* s = d->userdata + inflow_offset_ + 3 * rotor;
  return {s[0], {s[1], s[2]}};
}

void BladeElementRotor::reset(const mjModel*, mjData* d) const {
  for (int i = 0; i < 3 * static_cast<int>(rotors_.size()); ++i) d->userdata[inflow_offset_ + i] = 0;
}

void BladeElementRotor::step(const mjModel* m, mjData* d, const StepContext& ctx) const {
  if (!aero_on_) return;
  const int n_elements = static_cast<int>(elements_.size());
  for (std::size_t ir = 0; ir < rotors_.size(); ++ir) {
    const RotorRef& rotor = rotors_[ir];
    const double s = rotor.spin_sign;
    const double lift_factor = lift_factor_[ir];
    const double omega = d->qvel[rotor.spin_dof];  // positive in the rotor's drive direction

    double R_WR[9], p_WR[3];
    rotor_frame_W(d, rotor, R_WR, p_WR);
    const double n_W[3] = {R_WR[2], R_WR[5], R_WR[8]};

    // Free stream at the hub: axial (climb) and edgewise components.
    double v_hub_W[3], w_hub_W[3], wind_W[3], v_rel_W[3];
    body_point_velocity_W(m, d, rotor.hub_body, p_WR, v_hub_W, w_hub_W);
    ctx.wind->velocity_W(p_WR, d->time, wind_W);
    mju_sub3(v_rel_W, wind_W, v_hub_W);
    const double v_axial = mju_dot3(v_rel_W, n_W);
    double v_edge_W[3];
    mju_addScl3(v_edge_W, v_rel_W, n_W, -v_axial);

    const double ground = (ground_on_ && n_W[2] > 0.2)
                              ? ground_effect_inflow_factor(p_WR[2] / n_W[2], radius_, min_height_ratio_)
                              : 1.0;

    double* inflow = d->userdata + inflow_offset_ + 3 * ir;
    const double v0 = inflow_on_ ? inflow[0] : 0.0;
    const double w_W[3] = {inflow[1] * R_WR[0] + inflow[2] * R_WR[1],
                           inflow[1] * R_WR[3] + inflow[2] * R_WR[4],
                           inflow[1] * R_WR[6] + inflow[2] * R_WR[7]};
    const double tip_speed = std::max(std::fabs(omega) * radius_, 1.0);
    const double lambda_tip = (-v_axial + ground * v0) / tip_speed;

    RotorAirLoads loads{0.0, {0.0, 0.0}, -v_axial, mju_norm3(v_edge_W)};
    double shaft_torque = 0.0;

    for (int kb = 0; kb < kBlades; ++kb) {
      const int body = rotor.blades[kb].body;
      const double* R_WB = d->xmat + 9 * body;
      const double* p_WB = d->xpos + 3 * body;
      double v_W[3], w_body_W[3];
      body_point_velocity_W(m, d, body, p_WB, v_W, w_body_W);
      // Air velocity relative to the blade origin, and the blade's rotation, in the blade frame.
      double air_W[3], air_B[3], w_B[3], n_B[3];
      mju_sub3(air_W, wind_W, v_W);
      rotate_to_frame(air_B, R_WB, air_W);
      rotate_to_frame(w_B, R_WB, w_body_W);
      rotate_to_frame(n_B, R_WB, n_W);
      const double span_w = R_WB[0] * w_W[0] + R_WB[3] * w_W[1] + R_WB[6] * w_W[2];

      double f_B[3] = {0, 0, 0}, tau_B[3] = {0, 0, 0};
      double thrust = 0.0, moment1 = 0.0;
      for (int k = 0; k < n_elements; ++k) {
        const Element& el = elements_[k];
        const double v_induced =
            inflow_on_ ? ground * (v0 + (el.r_m / radius_) * span_w) : 0.0;
        // Section flow (chordwise y, normal z), spanwise flow neglected.
        const double uy = air_B[1] - w_B[2] * el.s_m - v_induced * n_B[1];
        const double uz = air_B[2] + w_B[1] * el.s_m - v_induced * n_B[2];
        const double speed = std::sqrt(uy * uy + uz * uz);
        if (speed < 1e-6) continue;
        const double inflow_angle = precise_atan2(-uz, -s * uy);  // <= 2 ulp from std::atan2
        double alpha = el.pitch_rad - inflow_angle;
        if (alpha > M_PI) alpha -= 2 * M_PI;
        if (alpha < -M_PI) alpha += 2 * M_PI;
        const LiftDrag ld = polar_(alpha);
        const double cl = ld.cl * tip_loss(k, lambda_tip) * lift_factor;
        // Lift along s*(0, uz, -uy)/|u|, drag along (0, uy, uz)/|u|.
        const double h = 0.5 * rho_ * speed * el.chord_dr;
        const double fy = h * (cl * s * uz + ld.cd * uy);
        const double fz = h * (-cl * s * uy + ld.cd * uz);
        f_B[1] += fy;
        f_B[2] += fz;
        tau_B[1] -= el.s_m * fz;
        tau_B[2] += el.s_m * fy;
        const double dT = fy * n_B[1] + fz * n_B[2];
        thrust += dT;
        moment1 += dT * el.r_m;
      }
      // Apply at the blade's centre of mass (xfrc_applied convention).
      double f_W[3], tau_W[3], arm[3], extra[3];
      mju_rotVecMat(f_W, f_B, R_WB);
      mju_rotVecMat(tau_W, tau_B, R_WB);
      mju_sub3(arm, p_WB, d->xipos + 3 * body);
      mju_cross(extra, arm, f_W);
      double* xfrc = d->xfrc_applied + 6 * body;
      mju_addTo3(xfrc, f_W);
      mju_addTo3(xfrc + 3, tau_W);
      mju_addTo3(xfrc + 3, extra);
      // Rotor-level loads for the inflow model and telemetry.
      loads.thrust_n += thrust;
      const double ex = R_WB[0] * R_WR[0] + R_WB[3] * R_WR[3] + R_WB[6] * R_WR[6];
      const double ey = R_WB[0] * R_WR[1] + R_WB[3] * R_WR[4] + R_WB[6] * R_WR[7];
      loads.moment1_R[0] += moment1 * ex;
      loads.moment1_R[1] += moment1 * ey;
      double hub_arm[3], tau_hub[3];
      mju_sub3(hub_arm, p_WB, p_WR);
      mju_cross(tau_hub, hub_arm, f_W);
      mju_addTo3(tau_hub, tau_W);
      shaft_torque += mju_dot3(tau_hub, n_W);
    }

    if (inflow_on_) {
      InflowState state{inflow[0], {inflow[1], inflow[2]}};
      advance_inflow(inflow_model_, rho_, radius_, omega, loads, m->opt.timestep, state);
      inflow[0] = state.v0_m_s;
      inflow[1] = state.w_R[0];
      inflow[2] = state.w_R[1];
    }
    double* tel = telemetry_out(d, static_cast<int>(ir));
    tel[RotorAeroTelemetry::kThrust] = loads.thrust_n;
    tel[RotorAeroTelemetry::kMoment1] = loads.moment1_R[0];
    tel[RotorAeroTelemetry::kMoment1 + 1] = loads.moment1_R[1];
    tel[RotorAeroTelemetry::kShaftTorque] = shaft_torque;
    tel[RotorAeroTelemetry::kInflowV0] = ground * v0;
    tel[RotorAeroTelemetry::kGroundFactor] = ground;
  }
}

}  // namespace hongsim
