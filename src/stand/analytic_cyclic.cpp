#include "stand/analytic_cyclic.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "physics/airfoil_polar.h"
#include "physics/rotor_geometry.h"
#include "sim/params.h"

namespace hongsim {
namespace {

using cd = std::complex<double>;
constexpr int kBlades = 2;
const Eigen::Vector3d kZ(0, 0, 1);  // thrust and spin axis of the rotor frame (= hub frame at qpos0)

Eigen::Matrix3d rotation(const double* quat) {
  double r[9];
  mju_quat2Mat(r, quat);
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r);
}

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double v) {
  if (v <= x.front()) return y.front();
  for (std::size_t i = 1; i < x.size(); ++i)
    if (v <= x[i]) return y[i - 1] + (y[i] - y[i - 1]) * (v - x[i - 1]) / (x[i] - x[i - 1]);
  return y.back();
}

// The strip model's parameters, read from the MJCF <custom> catalogue (blade_element.*).
struct Strip {
  struct Element { double r, s, chord_dr, pitch; };
  std::vector<Element> elements;
  double rho, radius, lift_factor = 1;
  AirfoilPolarParams polar;  // the section's data (its stall blend acts well below stall)
  bool tip_loss;
  // Per blade at qpos0, rotor frame: its origin, its axes (span x, chord y, normal z), hinge.
  Eigen::Vector3d origin[kBlades], hinge[kBlades], axis[kBlades];
  Eigen::Matrix3d frame[kBlades];
  // The flap hinge (zero axis for rigid blades): point and axis at qpos0.
  Eigen::Vector3d flap_point[kBlades], flap_axis[kBlades];
  double spin_sign;
};

Strip strip_from_model(const mjModel* m, const RotorRef& rotor, const AnalyticRotor& mech) {
  Strip st;
  st.rho = param(m, "air.density");
  st.radius = param(m, "blade_element.tip_radius");
  const int n = static_cast<int>(param(m, "blade_element.n_elements"));
  const double r0 = param(m, "blade_element.root_radius"), c0 = param(m, "blade_element.chord_root"),
               c1 = param(m, "blade_element.chord_tip"), p = param(m, "blade_element.geometric_pitch"),
               offset = param(m, "blade_element.collective_offset_deg") * M_PI / 180;
  const double dr = (st.radius - r0) / n;
  for (int k = 0; k < n; ++k) {
    const double r = r0 + (k + 0.5) * dr;
    const double chord = c0 + (c1 - c0) * (r - r0) / (st.radius - r0);
    st.elements.push_back({r, r - rotor.hinge_offset_m, chord * dr, std::atan2(p, 2 * M_PI * r) + offset});
  }
  st.polar = AirfoilPolarParams::from_model(m, "blade_element");
  st.tip_loss = param(m, "blade_element.tip_loss") != 0;
  if (has_param(m, "rotor_thrust_loss.fraction")) st.lift_factor = 1 - param_vector(m, "rotor_thrust_loss.fraction").at(0);
  st.spin_sign = rotor.spin_sign;
  for (int i = 0; i < kBlades; ++i) {
    const int b = rotor.blades[i].body;
    st.frame[i] = rotation(m->body_quat + 4 * b);
    st.origin[i] = Eigen::Vector3d(m->body_pos + 3 * b);
    st.hinge[i] = mech.blades[i].hinge_H;
    st.axis[i] = mech.blades[i].axis_H;
    st.flap_point[i] = mech.blades[i].flap ? mech.blades[i].flap_point_H : mech.blades[i].hinge_H;
    st.flap_axis[i] = mech.blades[i].flap_axis_H;  // zero for rigid blades
  }
  return st;
}

double prandtl(double x, double lambda) {
  const double phi = std::atan2(std::max(lambda, 1e-4), x);
  const double f = 0.5 * kBlades * (1 - x) / (x * std::sin(phi));
  return (2 / M_PI) * std::acos(std::exp(-f));
}

// The state the strip loads depend on: hinge angles and rates (lead-lag b, flap f), the hub's
// rate about z (signed), the first-harmonic inflow gradient in the hub frame, the uniform
// induced velocity.
struct AeroState {
  double b[kBlades] = {0, 0}, bd[kBlades] = {0, 0}, f[kBlades] = {0, 0}, fd[kBlades] = {0, 0};
  double spin_z = 0;
  double w[2] = {0, 0};
  double v0 = 0;
};
// Loads on the rotor: generalized forces (about z on the whole rotor; about each lead-lag and
// flap hinge), the moment about the rotor frame's origin, the thrust and its first moment (hub
// frame).
struct AeroLoads {
  double torque_z = 0, hinge[kBlades] = {0, 0}, flap[kBlades] = {0, 0};
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double thrust = 0;
  Eigen::Vector2d moment1 = Eigen::Vector2d::Zero();
  // Rows: the generalized forces on (phi, b1, b2, f1, f2), then kOutputRow...: moment x, y,
  // first moment x, y, thrust, moment z.
  static constexpr int kOutputRow = 5;
  Eigen::VectorXd vector() const {
    Eigen::VectorXd v(11);
    v << torque_z, hinge[0], hinge[1], flap[0], flap[1], moment.x(), moment.y(), moment1.x(), moment1.y(), thrust, moment.z();
    return v;
  }
};

AeroLoads strip_loads(const Strip& st, const AeroState& x, double tip_lambda) {
  AeroLoads out;
  const double s = st.spin_sign;
  for (int i = 0; i < kBlades; ++i) {
    // Turned by the lead-lag hinge, then by the flap hinge about its turned axis.
    const Eigen::Matrix3d Rb = Eigen::AngleAxisd(x.b[i], st.axis[i]).toRotationMatrix();
    const Eigen::Vector3d& h = st.hinge[i];
    const Eigen::Vector3d o = h + Rb * (st.flap_point[i] - h), e_flap = Rb * st.flap_axis[i];
    const Eigen::Matrix3d R = (x.f[i] != 0 ? Eigen::AngleAxisd(x.f[i], e_flap).toRotationMatrix() : Eigen::Matrix3d::Identity()) * Rb;
    const Eigen::Matrix3d B = R * st.frame[i];
    const Eigen::Vector3d ex = B.col(0), ey = B.col(1), ez = B.col(2);
    const Eigen::Vector3d origin = o + R * (st.origin[i] - st.flap_point[i]);
    for (const auto& el : st.elements) {
      const Eigen::Vector3d p = origin + el.s * ex;
      const Eigen::Vector3d v =
          x.spin_z * kZ.cross(p) + x.bd[i] * st.axis[i].cross(p - h) + x.fd[i] * e_flap.cross(p - o);
      const double v_ind = x.v0 + (el.r / st.radius) * (x.w[0] * ex.x() + x.w[1] * ex.y());
      const Eigen::Vector3d u = -v - v_ind * kZ;
      const double ut = -s * u.dot(ey), up = -u.dot(ez);
      if (ut <= 1e-6) continue;
      const double alpha = el.pitch - up / ut;
      const double tip = st.tip_loss ? prandtl(el.r / st.radius, tip_lambda) : 1.0;
      const LiftDrag ld = airfoil_polar(st.polar, alpha);
      const double cl = ld.cl * tip * st.lift_factor, cdr = ld.cd;
      const double q = 0.5 * st.rho * el.chord_dr;
      const Eigen::Vector3d F = q * (cl * ut * ut - cdr * up * ut) * ez - s * q * (cl * up * ut + cdr * ut * ut) * ey;
      out.torque_z += F.dot(kZ.cross(p));
      out.hinge[i] += F.dot(st.axis[i].cross(p - h));
      out.flap[i] += F.dot(e_flap.cross(p - o));
      out.moment += p.cross(F);
      const double dT = F.dot(kZ);
      out.thrust += dT;
      out.moment1 += dT * el.r * Eigen::Vector2d(ex.x(), ex.y());
    }
  }
  return out;
}

// An in-plane vector oscillating at 1/rev in the hub frame, x(t) = Re(X_x e^{i Omega t}) and
// y(t) = Re(X_y e^{i Omega t}), is as a complex number x + i y = P e^{i Omega t} + Q e^{-i Omega t}.
// Seen from the mount, where the hub has turned by s Omega t, it is e^{i s Omega t} (x + i y):
// a steady part (Q for s = +1, P for s = -1) and a 2/rev part (the other).
struct Rotating { cd P, Q; };
Rotating rotating(cd X_x, cd X_y) { return {0.5 * (X_x + cd(0, 1) * X_y), 0.5 * (std::conj(X_x) + cd(0, 1) * std::conj(X_y))}; }
Eigen::Vector2d mount_steady(cd X_x, cd X_y, double s) {
  const Rotating r = rotating(X_x, X_y);
  const cd steady = s > 0 ? r.Q : r.P;
  return {steady.real(), steady.imag()};
}

}  // namespace

AnalyticCyclic analytic_cyclic(const mjModel* m, double throttle, const AnalyticCyclicOptions& o) {
  const auto rotors = find_rotors(m);
  if (rotors.empty()) throw std::runtime_error("analytic cyclic: the model has no rotor");
  const RotorRef& ref = rotors.front();
  const AnalyticRotor mech = analytic_rotor_from_model(m, ref);
  const Strip st = strip_from_model(m, ref, mech);
  const double s = ref.spin_sign, u0 = throttle;
  const bool aero = o.aerodynamics && effect_enabled(m, "blade_element");
  const bool inflow = aero && effect_enabled(m, "induced_inflow");
  const bool harmonic = inflow && o.first_harmonic_inflow && param(m, "induced_inflow.model") == 2;

  // The motor and the pack.
  const double k_e = 60.0 / (2 * M_PI * param(m, "motor_esc.kv_rpm_per_v"));
  const double R = param(m, "motor_esc.resistance_ohm"), L = param(m, "motor_esc.inductance_h");
  const double i_noload = param(m, "motor_esc.no_load_current_a");
  const bool pack = effect_enabled(m, "battery");
  const double r_pack = pack ? param(m, "battery.internal_resistance_ohm") : 0.0;
  const double v_oc = param(m, "battery.cells") *
                      interpolate(param_vector(m, "battery.ocv_soc"), param_vector(m, "battery.ocv_cell_v"), param(m, "battery.initial_soc"));
  const double r_eff = R + u0 * u0 * r_pack;

  // Steady state: speed (motor torque = air torque), hinge equilibrium, momentum inflow. The
  // coordinates q = (phi, b1, b2[, f1, f2]) (stand/analytic_rotor.h).
  const int n = analytic_coordinates(mech), nb = n - 1;
  AnalyticCyclic out{};
  out.throttle = throttle;
  out.flap = n == 5;
  double omega = 400, v0 = inflow ? 5.0 : 0.0;
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
  AeroLoads steady;
  auto tip_lambda = [&](double w) { return v0 / std::max(w * st.radius, 1.0); };
  auto aero_state = [&](const Eigen::VectorXd& q) {
    AeroState x;
    for (int k = 0; k < kBlades; ++k) {
      x.b[k] = q[1 + k];
      if (n == 5) x.f[k] = q[3 + k];
    }
    x.spin_z = s * omega;
    x.v0 = v0;
    return x;
  };
  for (int it = 0; it < 200; ++it) {
    steady = aero ? strip_loads(st, aero_state(q0), tip_lambda(omega)) : AeroLoads{};
    const double i = (u0 * v_oc - k_e * omega) / r_eff;
    const double q_motor = k_e * (i - i_noload), q_air = -s * steady.torque_z;  // drive direction
    const double slope = k_e * k_e / r_eff + 2 * std::max(q_air, 0.0) / omega;
    const double step = (q_motor - q_air) / slope;
    omega = std::max(omega + step, 1.0);
    if (inflow) v0 = 0.5 * v0 + 0.5 * std::sqrt(std::max(steady.thrust, 0.0) / (2 * st.rho * M_PI * st.radius * st.radius));
    // Hinges: centrifugal (and spring) moment + the air's = 0, Newton on the mechanics' stiffness.
    const AnalyticLinearMechanics lm = analytic_linear_mechanics(mech, q0, s * omega);
    const Eigen::VectorXd g = lm.centrifugal.tail(nb) + steady.vector().segment(1, nb);
    const Eigen::VectorXd dq = lm.K.bottomRightCorner(nb, nb).ldlt().solve(g);
    q0.tail(nb) += dq;
    if (std::fabs(step) < 1e-9 * omega && dq.cwiseAbs().maxCoeff() < 1e-12 && it > 20) break;
  }
  out.omega_rad_s = omega;
  out.thrust_n = steady.thrust;
  out.shaft_torque_n_m = steady.torque_z;
  out.induced_m_s = v0;
  for (int k = 0; k < kBlades; ++k) {
    out.equilibrium_angle_rad[k] = q0[1 + k];
    out.flap_angle_rad[k] = n == 5 ? q0[3 + k] : 0.0;
  }

  // Mechanics about the steady state.
  const AnalyticLinearMechanics lm = analytic_linear_mechanics(mech, q0, s * omega);
  const Eigen::MatrixXd& M = lm.M;

  // The strip loads' derivatives: columns the blade coordinates, their rates, the hub rate, w_x, w_y.
  const int c_rate = nb, c_hub = 2 * nb, c_w = 2 * nb + 1, n_cols = 2 * nb + 3;
  const int kOut = AeroLoads::kOutputRow;
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(11, n_cols);
  if (aero) {
    for (int c = 0; c < n_cols; ++c) {
      const double step = c < c_rate ? 1e-5 : c < c_w ? 1e-3 : 1e-4;
      AeroState lo = aero_state(q0), hi = lo;
      auto nudge = [&](AeroState& x, double d) {
        if (c < c_rate) (c < 2 ? x.b[c] : x.f[c - 2]) += d;
        else if (c < c_hub) (c - c_rate < 2 ? x.bd[c - c_rate] : x.fd[c - c_rate - 2]) += d;
        else if (c == c_hub) x.spin_z += d;
        else x.w[c - c_w] += d;
      };
      nudge(lo, -step);
      nudge(hi, step);
      J.col(c) = (strip_loads(st, hi, tip_lambda(omega)).vector() - strip_loads(st, lo, tip_lambda(omega)).vector()) / (2 * step);
    }
  }
  // Generalized forces (rows 0..n-1) on q, q'.
  Eigen::MatrixXd Ka = Eigen::MatrixXd::Zero(n, n), Da = Eigen::MatrixXd::Zero(n, n);
  Ka.block(0, 1, n, nb) = J.block(0, 0, n, nb);
  Da.block(0, 1, n, nb) = J.block(0, c_rate, n, nb);
  Da.col(0) = J.block(0, c_hub, n, 1);
  const Eigen::MatrixXd K_tot = lm.K - Ka, D_air = lm.D - Da;

  // Modes with the motor as a quasi-static damper on the hub (its L/R is 0.25 ms). A flap
  // mode is collective when both tips rise together along the shaft.
  {
    Eigen::MatrixXd Dq = D_air;
    Dq(0, 0) += k_e * k_e / r_eff;
    double rise[kBlades] = {0, 0};
    if (n == 5)
      for (int k = 0; k < kBlades; ++k) {
        const Eigen::Vector3d tip = st.origin[k] + st.radius * st.frame[k].col(0);
        rise[k] = kZ.dot(mech.blades[k].flap_axis_H.cross(tip - mech.blades[k].flap_point_H));
      }
    const AnalyticModes modes = analytic_modes_of(M, Dq, K_tot, omega, M(0, 1), M(0, 2), rise[0], rise[1]);
    out.collective = modes.collective;
    out.differential = modes.differential;
    out.flap_collective = modes.flap_collective;
    out.flap_differential = modes.flap_differential;
  }

  // The 1/rev forcing. The law's throttle cos(theta_est - phi) at phi = 0 and A = 1, theta = s
  // Omega t: its phasor e^{i s delta}, delta the encoder's offset less its filter delay's turn;
  // then the 1 kHz hold (half a period, and its sinc), the ESC's latency and first-order lag.
  const double delta = param(m, "encoder.offset_residual_deg") * M_PI / 180 -
                       s * omega * (has_param(m, "encoder.filter_delay_s") ? param(m, "encoder.filter_delay_s") : 0.0);
  const double hold = 1e-3;  // StandOptions::mixer_rate_hz
  const double latency = 0.5 * hold + param(m, "motor_esc.latency_s");
  const double tau_esc = has_param(m, "esc_lag.tau_s") ? param(m, "esc_lag.tau_s") : 0.0;
  const double x_hold = 0.5 * omega * hold;
  const cd i1(0, 1);
  const cd throttle_phasor = std::exp(i1 * (s * delta - omega * latency)) * (std::sin(x_hold) / x_hold) / (1.0 + i1 * omega * tau_esc);
  // The motor's hub torque per throttle, about z: s k_t (V_oc - 2 u R_pack i) / (R_eff + i Omega L);
  // its back-EMF damping through the same impedance.
  const double i_steady = (u0 * v_oc - k_e * omega) / r_eff;
  const cd Z = r_eff + i1 * omega * L;
  const cd torque_per_throttle = s * k_e * (v_oc - 2 * u0 * r_pack * i_steady) / Z;
  Eigen::MatrixXcd H = (-omega * omega) * M.cast<cd>() + (i1 * omega) * D_air.cast<cd>() + K_tot.cast<cd>();
  H(0, 0) += i1 * omega * k_e * k_e / Z;
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(H);

  // Response to the throttle (U) and to an inflow gradient given as its hub-frame phasors (w_x,
  // w_y): the hinge and hub phasors, the moment and the thrust's first moment (hub-frame phasors).
  struct Response { Eigen::VectorXcd q; cd moment[2], moment1[2]; };
  auto respond = [&](cd U, const Eigen::Vector2cd& w_H) {
    Eigen::VectorXcd f = J.block(0, c_w, n, 2).cast<cd>() * w_H;
    f[0] += torque_per_throttle * U;
    const Eigen::VectorXcd q = lu.solve(f);
    const Eigen::VectorXcd y =
        J.block(kOut, 0, 4, nb).cast<cd>() * q.tail(nb) +
        (i1 * omega) * (J.block(kOut, c_rate, 4, nb).cast<cd>() * q.tail(nb) + J.block(kOut, c_hub, 4, 1).cast<cd>() * q[0]) +
        J.block(kOut, c_w, 4, 2).cast<cd>() * w_H;
    return Response{q, {y[0], y[1]}, {y[2], y[3]}};
  };
  // The first-harmonic inflow (Pitt-Peters in hover, gap/induced_inflow.h) answers the first
  // moment seen from the mount: its steady part with w = m1 / (rho A R v0), its 2/rev part
  // through the state's time constant 16 / (45 pi lambda0 Omega). Back in the hub frame both
  // are 1/rev. A real-linear map of the four real numbers of (w_x, w_y), solved by its basis.
  const double k_inflow = st.rho * M_PI * std::pow(st.radius, 3) * std::max(v0, 1e-9);
  const double tau_w = 16.0 / (45 * M_PI * (v0 / (omega * st.radius)) * omega);
  auto inflow_of = [&](const Response& r) {
    const Rotating m1 = rotating(r.moment1[0], r.moment1[1]);
    const cd still = (s > 0 ? m1.Q : m1.P) / k_inflow;
    const cd twice = (s > 0 ? m1.P : m1.Q) / (k_inflow * (1.0 + i1 * s * 2.0 * omega * tau_w));
    const cd P = s > 0 ? twice : still, Q = s > 0 ? still : twice;
    return Eigen::Vector2cd(P + std::conj(Q), -i1 * (P - std::conj(Q)));
  };
  auto to_real = [](const Eigen::Vector2cd& w) { return Eigen::Vector4d(w[0].real(), w[0].imag(), w[1].real(), w[1].imag()); };
  auto from_real = [](const Eigen::Vector4d& v) { return Eigen::Vector2cd(cd(v[0], v[1]), cd(v[2], v[3])); };
  Eigen::Vector2cd w_H = Eigen::Vector2cd::Zero();
  const Response base = respond(throttle_phasor, w_H);
  out.moment_without_inflow_feedback_n_m = mount_steady(base.moment[0], base.moment[1], s).norm();
  if (harmonic && v0 > 0) {
    Eigen::Matrix4d T;
    for (int c = 0; c < 4; ++c) T.col(c) = to_real(inflow_of(respond(0.0, from_real(Eigen::Vector4d::Unit(c)))));
    w_H = from_real((Eigen::Matrix4d::Identity() - T).inverse() * to_real(inflow_of(base)));
  }
  const Response full = respond(throttle_phasor, w_H);
  const Eigen::Vector2d moment = mount_steady(full.moment[0], full.moment[1], s);
  // Phasors on e^{i Omega t} are on e^{i theta} for s = +1 and their conjugates for s = -1.
  auto on_theta = [s](cd x) { return s > 0 ? x : std::conj(x); };
  out.hinge_response_rad[0] = on_theta(full.q[1]);
  out.hinge_response_rad[1] = on_theta(full.q[2]);
  if (n == 5) {
    out.flap_response_rad[0] = on_theta(full.q[3]);
    out.flap_response_rad[1] = on_theta(full.q[4]);
  }
  out.hub_speed_response_rad_s = on_theta(i1 * omega * s * full.q[0]);
  out.k_a_n_m = moment.norm();
  // The stand's convention (stand_rig.cpp): the thrust excess sits at atan2(M_x, -M_y), and
  // gamma0 is how far it lies beyond the command (phi = 0) in the spin direction.
  double g = s * std::atan2(moment.x(), -moment.y()) * 180 / M_PI;
  out.gamma0_deg = std::remainder(g, 360.0);
  return out;
}

}  // namespace hongsim
