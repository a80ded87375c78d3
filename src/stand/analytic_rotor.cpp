#include "stand/analytic_rotor.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "physics/blade_flap.h"
#include "sim/params.h"

namespace hongsim {
namespace {

const Eigen::Vector3d kSpinAxis_H(0, 0, 1);  // the hub frame's z (rotor_geometry.h)

Eigen::Matrix3d rotation(const double* quat) {
  double r[9];
  mju_quat2Mat(r, quat);
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r);
}

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& n) {
  Eigen::Matrix3d x;
  x << 0, -n.z(), n.y(), n.z(), 0, -n.x(), -n.y(), n.x(), 0;
  return x;
}

// Inertia tensor about the body's centre of mass, in its parent's frame (body frame at qpos0).
Eigen::Matrix3d inertia_at_com(const mjModel* m, int body, const Eigen::Matrix3d& R_parent_body) {
  const Eigen::Matrix3d R = R_parent_body * rotation(m->body_iquat + 4 * body);
  const Eigen::Vector3d I(m->body_inertia[3 * body], m->body_inertia[3 * body + 1], m->body_inertia[3 * body + 2]);
  return R * I.asDiagonal() * R.transpose();
}

}  // namespace

AnalyticRotor analytic_rotor_from_model(const mjModel* m, const RotorRef& rotor) {
  const Eigen::Vector3d spin_axis(m->jnt_axis + 3 * m->dof_jntid[rotor.spin_dof]);
  if ((spin_axis.cwiseAbs() - kSpinAxis_H).norm() > 1e-9)
    throw std::runtime_error("analytic rotor: the spin joint's axis must be the hub's z");
  for (int b = 0; b < m->nbody; ++b)
    for (const BladeRef& blade : rotor.blades)
      if (m->body_parentid[b] == blade.body)
        throw std::runtime_error("analytic rotor: a blade body must be rigid (no child bodies)");
  AnalyticRotor out;
  const int hub = rotor.hub_body;
  const Eigen::Vector3d hub_com(m->body_ipos + 3 * hub);
  const Eigen::Matrix3d hub_I = inertia_at_com(m, hub, Eigen::Matrix3d::Identity());
  const Eigen::Vector3d radial = hub_com - hub_com.dot(kSpinAxis_H) * kSpinAxis_H;
  out.hub_inertia = kSpinAxis_H.dot(hub_I * kSpinAxis_H) + m->body_mass[hub] * radial.squaredNorm() +
                    m->dof_armature[rotor.spin_dof];
  for (int i = 0; i < 2; ++i) {
    const BladeRef& ref = rotor.blades[i];
    const int b = ref.body;
    if (m->body_parentid[b] != hub) throw std::runtime_error("analytic rotor: a blade must hang on the hub body");
    const Eigen::Matrix3d R_HB = rotation(m->body_quat + 4 * b);
    const Eigen::Vector3d p_HB(m->body_pos + 3 * b);
    const int joint = m->dof_jntid[ref.hinge_dof];
    AnalyticBlade& blade = out.blades[i];
    blade.mass = m->body_mass[b];
    blade.hinge_H = p_HB + R_HB * Eigen::Vector3d(m->jnt_pos + 3 * joint);
    blade.axis_H = (R_HB * Eigen::Vector3d(m->jnt_axis + 3 * joint)).normalized();
    const Eigen::Vector3d c = p_HB + R_HB * Eigen::Vector3d(m->body_ipos + 3 * b) - blade.hinge_H;
    const Eigen::Matrix3d I_cm = inertia_at_com(m, b, R_HB);
    blade.first_moment_H = blade.mass * c;
    // integral r r^T dm about the centre of mass is tr(I)/2 - I; shifted to the hinge point.
    blade.second_moment_H = 0.5 * I_cm.trace() * Eigen::Matrix3d::Identity() - I_cm + blade.mass * c * c.transpose();
    blade.damping = m->dof_damping[ref.hinge_dof];
    const int flap = blade_flap_joint(m, rotor.index, i);
    if (flap >= 0) {
      blade.flap = true;
      blade.flap_point_H = p_HB + R_HB * Eigen::Vector3d(m->jnt_pos + 3 * flap);
      blade.flap_axis_H = (R_HB * Eigen::Vector3d(m->jnt_axis + 3 * flap)).normalized();
      blade.flap_stiffness = param(m, "blade_flap.stiffness_nm_rad");
      blade.flap_damping = param(m, "blade_flap.damping_nms_rad");
    }
  }
  if (out.blades[0].flap != out.blades[1].flap) throw std::runtime_error("analytic rotor: one blade flaps, the other not");
  return out;
}

int analytic_coordinates(const AnalyticRotor& rotor) { return rotor.blades[0].flap ? 5 : 3; }

namespace {

// The blades' share of the mass matrix (the hub's inertia is a constant, kept out of the finite
// differences so a heavy hub does not drown the blades' terms in round-off).
Eigen::MatrixXd blades_mass_matrix(const AnalyticRotor& rotor, const Eigen::VectorXd& q) {
  const int n = analytic_coordinates(rotor);
  if (q.size() != n) throw std::runtime_error("analytic mass matrix: wrong number of coordinates");
  const Eigen::Vector3d& z = kSpinAxis_H;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < 2; ++k) {
    const AnalyticBlade& b = rotor.blades[k];
    const Eigen::Vector3d& h = b.hinge_H;
    const Eigen::Vector3d& n_lag = b.axis_H;
    // Moments about the flap point (the hinge point without flap), at qpos0.
    const Eigen::Vector3d o = b.flap ? b.flap_point_H : h, d = o - h;
    const Eigen::Vector3d S1_o = b.first_moment_H - b.mass * d;
    const Eigen::Matrix3d S2_o = b.second_moment_H - b.first_moment_H * d.transpose() - d * b.first_moment_H.transpose() +
                                 b.mass * d * d.transpose();
    const Eigen::Matrix3d I_o = S2_o.trace() * Eigen::Matrix3d::Identity() - S2_o;
    // Turned by the lead-lag hinge, then by the flap hinge about its turned axis.
    const Eigen::Matrix3d R_lag = Eigen::AngleAxisd(q[1 + k], n_lag).toRotationMatrix();
    const Eigen::Vector3d P = h + R_lag * d, e_flap = R_lag * b.flap_axis_H;
    const Eigen::Matrix3d R = (b.flap ? Eigen::AngleAxisd(q[3 + k], e_flap).toRotationMatrix() : Eigen::Matrix3d::Identity()) * R_lag;
    const Eigen::Vector3d S1 = R * S1_o;
    const Eigen::Matrix3d I_P = R * I_o * R.transpose();
    // Velocity of P and angular velocity, per generalized rate (phi', b', f').
    const int m = b.flap ? 3 : 2;
    Eigen::Matrix3Xd V = Eigen::Matrix3Xd::Zero(3, m), W = Eigen::Matrix3Xd::Zero(3, m);
    V.col(0) = z.cross(P);
    V.col(1) = n_lag.cross(P - h);
    W.col(0) = z;
    W.col(1) = n_lag;
    if (b.flap) W.col(2) = e_flap;
    // T = 1/2 m |V u|^2 + (W u).(S1 x V u) + 1/2 (W u)' I_P (W u).
    const Eigen::MatrixXd X = W.transpose() * cross_matrix(S1) * V;
    const Eigen::MatrixXd Mk = b.mass * V.transpose() * V + X + X.transpose() + W.transpose() * I_P * W;
    const int idx[3] = {0, 1 + k, 3 + k};
    for (int r = 0; r < m; ++r)
      for (int c = 0; c < m; ++c) M(idx[r], idx[c]) += Mk(r, c);
  }
  return M;
}

}  // namespace

Eigen::MatrixXd analytic_mass_matrix(const AnalyticRotor& rotor, const Eigen::VectorXd& q) {
  Eigen::MatrixXd M = blades_mass_matrix(rotor, q);
  M(0, 0) += rotor.hub_inertia;
  return M;
}

AnalyticLinearMechanics analytic_linear_mechanics(const AnalyticRotor& rotor, const Eigen::VectorXd& q0, double spin) {
  const int n = analytic_coordinates(rotor);
  AnalyticLinearMechanics out;
  out.M = analytic_mass_matrix(rotor, q0);
  // First derivatives of M's column 0 (hub row/column) and the Hessian of M_00, in the blade
  // coordinates (nothing depends on phi).
  const double h1 = 1e-6, h2 = 1e-4;
  std::vector<Eigen::VectorXd> dcol(n, Eigen::VectorXd::Zero(n));
  auto m_at = [&](int i, double di, int j, double dj) {
    Eigen::VectorXd q = q0;
    if (i > 0) q[i] += di;
    if (j > 0) q[j] += dj;
    return blades_mass_matrix(rotor, q);
  };
  for (int i = 1; i < n; ++i) dcol[i] = (m_at(i, h1, 0, 0).col(0) - m_at(i, -h1, 0, 0).col(0)) / (2 * h1);
  Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i)
    for (int j = i; j < n; ++j) {
      const double v = (m_at(i, h2, j, h2)(0, 0) - m_at(i, h2, j, -h2)(0, 0) - m_at(i, -h2, j, h2)(0, 0) +
                        m_at(i, -h2, j, -h2)(0, 0)) / (4 * h2 * h2);
      hess(i, j) = hess(j, i) = v;
    }
  out.D = Eigen::MatrixXd::Zero(n, n);
  out.K = -0.5 * spin * spin * hess;
  out.centrifugal = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    out.centrifugal[i] = 0.5 * spin * spin * dcol[i][0];
    for (int l = 0; l < n; ++l) out.D(i, l) = spin * (dcol[l][i] - dcol[i][l]);
  }
  out.D(0, 0) += rotor.hub_damping;
  for (int k = 0; k < 2; ++k) {
    out.D(1 + k, 1 + k) += rotor.blades[k].damping;
    if (!rotor.blades[k].flap) continue;
    out.D(3 + k, 3 + k) += rotor.blades[k].flap_damping;
    out.K(3 + k, 3 + k) += rotor.blades[k].flap_stiffness;
    out.centrifugal[3 + k] -= rotor.blades[k].flap_stiffness * q0[3 + k];
  }
  return out;
}

double motor_hub_damping(const mjModel* m, double u) {
  const double k_e = 60.0 / (2 * M_PI * param(m, "motor_esc.kv_rpm_per_v"));
  return k_e * k_e / (param(m, "motor_esc.resistance_ohm") + u * u * param(m, "battery.internal_resistance_ohm"));
}

BladeTerms blade_terms(const AnalyticBlade& b, double angle) {
  const Eigen::Vector3d& z = kSpinAxis_H;
  const Eigen::Vector3d& h = b.hinge_H;
  const Eigen::Vector3d& n = b.axis_H;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, n).toRotationMatrix();
  const Eigen::Matrix3d N = cross_matrix(n);  // dR/db = N R
  const Eigen::Vector3d s = R * b.first_moment_H;
  const Eigen::Matrix3d Q = R * b.second_moment_H * R.transpose();
  const double trE = b.second_moment_H.trace(), zh = z.dot(h);
  BladeTerms t;
  // J_z = integral |z x q|^2 dm, q = h + R r: |q|^2 - (z.q)^2 integrated.
  t.j_z = b.mass * h.squaredNorm() + 2 * h.dot(s) + trE - b.mass * zh * zh - 2 * zh * z.dot(s) - z.dot(Q * z);
  const Eigen::Matrix3d dQ = N * Q + Q * N.transpose();
  const Eigen::Matrix3d ddQ = N * N * Q + 2 * N * Q * N.transpose() + Q * (N * N).transpose();
  t.dj_z = 2 * h.dot(N * s) - 2 * zh * z.dot(N * s) - z.dot(dQ * z);
  t.ddj_z = 2 * h.dot(N * N * s) - 2 * zh * z.dot(N * N * s) - z.dot(ddQ * z);
  // C = integral (z x q).(n x R r) dm = (z.n)(q.R r) - (z.R r)(q.n), integrated.
  t.coupling = z.dot(n) * (h.dot(s) + trE) - h.dot(n) * z.dot(s) - z.dot(Q * n);
  t.hinge_inertia = trE - n.dot(b.second_moment_H * n);
  return t;
}

AnalyticModes analytic_modes_of(const Eigen::MatrixXd& M, const Eigen::MatrixXd& D, const Eigen::MatrixXd& K, double omega,
                                double coupling1, double coupling2, double tip_rise1, double tip_rise2) {
  const int n = static_cast<int>(M.rows());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  const Eigen::MatrixXd Minv = M.inverse();
  A.bottomLeftCorner(n, n) = -Minv * K;
  A.bottomRightCorner(n, n) = -Minv * D;
  Eigen::EigenSolver<Eigen::MatrixXd> eig(A);
  // Collective: the blades move along the hub-coupling vector (C_1, C_2), so they turn the hub;
  // differential: across it, the hub still. (By the shape, not the hub's share, which a heavy
  // hub makes vanish for both.)
  const Eigen::Vector2d c(coupling1, coupling2);
  const Eigen::Vector2d along = c.norm() > 0 ? Eigen::Vector2d(c.normalized()) : Eigen::Vector2d(M_SQRT1_2, M_SQRT1_2);
  AnalyticModes out;
  // Flap modes: a 2-bladed rotor's coning and differential flap sit at nearly one frequency,
  // where an eigensolver may return any mix of the two, so the pair is named together: the
  // more collective of the two is the collective one.
  struct FlapCandidate { AnalyticLagMode mode; double collective_share; };
  std::vector<FlapCandidate> flaps;
  for (int k = 0; k < 2 * n; ++k) {
    const std::complex<double> l = eig.eigenvalues()[k];
    if (l.imag() <= 0) continue;
    const Eigen::VectorXcd v = eig.eigenvectors().col(k);
    const AnalyticLagMode mode{l.imag() / omega, -l.real() / std::abs(l)};
    const double lag_energy = M(1, 1) * std::norm(v[1]) + M(2, 2) * std::norm(v[2]);
    const double flap_energy = n == 5 ? M(3, 3) * std::norm(v[3]) + M(4, 4) * std::norm(v[4]) : 0.0;
    if (flap_energy > lag_energy) {
      const double same = std::abs(tip_rise1 * v[3] + tip_rise2 * v[4]), opposite = std::abs(tip_rise1 * v[3] - tip_rise2 * v[4]);
      flaps.push_back({mode, same / std::max(same + opposite, 1e-300)});
    } else {
      const std::complex<double> on = along[0] * v[1] + along[1] * v[2], off = -along[1] * v[1] + along[0] * v[2];
      (std::abs(on) >= std::abs(off) ? out.collective : out.differential) = mode;
    }
  }
  std::sort(flaps.begin(), flaps.end(), [](const FlapCandidate& a, const FlapCandidate& b) { return a.collective_share > b.collective_share; });
  if (!flaps.empty()) (flaps[0].collective_share >= 0.5 || flaps.size() > 1 ? out.flap_collective : out.flap_differential) = flaps[0].mode;
  if (flaps.size() > 1) out.flap_differential = flaps[1].mode;
  return out;
}

void lag_modes_of(const Eigen::Matrix3d& M, const Eigen::Matrix3d& D, const Eigen::Matrix3d& K, double omega,
                  double coupling1, double coupling2, AnalyticLagMode& collective, AnalyticLagMode& differential) {
  const AnalyticModes modes = analytic_modes_of(M, D, K, omega, coupling1, coupling2);
  collective = modes.collective;
  differential = modes.differential;
}

AnalyticLagModes analytic_lag_modes(const AnalyticRotor& rotor, double omega) {
  AnalyticLagModes out{};
  // Centrifugal equilibrium: dJ_z/db = 0 (Newton from b = 0; J_z has its maximum there for a
  // stable hinge).
  BladeTerms t[2];
  for (int i = 0; i < 2; ++i) {
    double b = 0;
    for (int k = 0; k < 50; ++k) {
      const BladeTerms bt = blade_terms(rotor.blades[i], b);
      const double step = bt.dj_z / bt.ddj_z;
      b -= step;
      if (std::fabs(step) < 1e-14) break;
    }
    out.equilibrium_angle[i] = b;
    t[i] = blade_terms(rotor.blades[i], b);
  }
  // M q'' + D q' + K q = 0, q = (phi, b1, b2).
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero(), D = Eigen::Matrix3d::Zero(), K = Eigen::Matrix3d::Zero();
  M(0, 0) = rotor.hub_inertia + t[0].j_z + t[1].j_z;
  D(0, 0) = rotor.hub_damping;
  for (int i = 0; i < 2; ++i) {
    M(0, 1 + i) = M(1 + i, 0) = t[i].coupling;
    M(1 + i, 1 + i) = t[i].hinge_inertia;
    D(1 + i, 1 + i) = rotor.blades[i].damping;
    K(1 + i, 1 + i) = -0.5 * omega * omega * t[i].ddj_z;
  }
  lag_modes_of(M, D, K, omega, t[0].coupling, t[1].coupling, out.collective, out.differential);
  const double k1 = K(1, 1), i1 = M(1, 1), c1 = D(1, 1);
  const double wn = std::sqrt(k1 / i1), zeta = c1 / (2 * std::sqrt(k1 * i1));
  out.hub_held = {wn * std::sqrt(1 - zeta * zeta) / omega, zeta};
  return out;
}

}  // namespace hongsim
