#pragma once
// Control effectiveness of Hong He (what the actuators can do), separate from the allocation
// that inverts it (mixer.h), as in PX4's control allocation. Paper eq. (1) x eq. (2):
//
//   w = B u,   w = (f, tau_x, tau_y, tau_z)   (N, N m; body frame, f along -z_B)
//              u = (C_1 - C0, C_2 - C0, a_1, a_2, delta_1, delta_2)
//
//       [  K_t     K_t    0    0     0       0     ]
//   B = [ -L K_t   L K_t  0    0     0       0     ]   rotor 1 at +y: thrust along -z at
//       [  0       0      K_a  K_a  -K_ep   +K_ep  ]   +y gives -tau_x (paper eq. 1)
//       [  0       0      0    0     K_e     K_e   ]
//
// - C_i throttle of motor i; T_i = K_t (C_i - C0) is the thrust model linearised near hover
//   (C0 = 0: the paper's proportional model; C0 = U_h - T_h/K_t: the tangent at hover).
// - a_i = A_i cos(phi_i), the signed pitch amplitude of the swashplateless rotor i: phi_i in
//   {0, pi} puts the thrust excess of the disc at body +x (phi = 0) or -x (phi = pi), and a
//   thrust excess at azimuth psi (from body x about the thrust axis -z_B) makes the moment
//   e_r(psi) x (-z_B) = (sin psi, cos psi, 0): +tau_y for psi = 0 (tests/fsw_mixer_test.cpp
//   checks this on the MJCF rotor frames). tau_s,i = K_a a_i.
// - delta_j, the paper's elevon angle (+ = +yaw moment from either elevon), tau_e,j = K_e
//   delta_j. The MJCF hinge angle is h_1 = +delta_1, h_2 = -delta_2: both hinge axes are
//   +y, a positive hinge angle swings the trailing edge towards +x, the propwash (along +z,
//   towards the tail) is turned towards +x and pushes the elevon towards -x; at r = (0,
//   +-y_e, z_e) that is tau = r x (-F x) = (0, -z_e F, +-y_e F): +yaw on elevon 1, -yaw on
//   elevon 2, -pitch on both. Hence the pitch column -K_ep h_j = (-K_ep delta_1, +K_ep
//   delta_2). The paper's eq. (1) leaves the elevons' pitch out (K_ep = 0 for SEA, where
//   delta_1 = delta_2 cancels it anyway); the CEA pitches with it (K_a = 0).
#include <Eigen/Dense>

namespace hongsim::mixer {

using Wrench = Eigen::Matrix<double, 4, 1>;          // f, tau_x, tau_y, tau_z
using ActuatorVector = Eigen::Matrix<double, 6, 1>;  // C1-C0, C2-C0, a1, a2, delta1, delta2
using Effectiveness = Eigen::Matrix<double, 4, 6>;
using Allocation = Eigen::Matrix<double, 6, 4>;

enum ActuatorIndex { kC1 = 0, kC2, kA1, kA2, kDelta1, kDelta2 };
enum WrenchIndex { kThrust = 0, kTauX, kTauY, kTauZ };

struct EffectivenessParams {
  double K_t = 0;    // N per unit throttle (thrust model slope)
  double L = 0;      // m, body-y distance of each rotor from the centre of mass
  double K_a = 0;    // N m per unit sinusoidal amplitude (0: no swashplateless pitch)
  double K_e = 0;    // N m of yaw per rad of elevon angle delta, per elevon
  double K_ep = 0;   // N m of pitch per rad of elevon hinge angle, per elevon (0: ignored)
};

inline Effectiveness effectiveness_matrix(const EffectivenessParams& p) {
  Effectiveness B = Effectiveness::Zero();
  B(kThrust, kC1) = p.K_t;
  B(kThrust, kC2) = p.K_t;
  B(kTauX, kC1) = -p.L * p.K_t;
  B(kTauX, kC2) = p.L * p.K_t;
  B(kTauY, kA1) = p.K_a;
  B(kTauY, kA2) = p.K_a;
  B(kTauY, kDelta1) = -p.K_ep;
  B(kTauY, kDelta2) = p.K_ep;
  B(kTauZ, kDelta1) = p.K_e;
  B(kTauZ, kDelta2) = p.K_e;
  return B;
}

// Minimum-norm right inverse B^T (B B^T)^-1: among all u with B u = w the one of least
// norm, which is the paper's equal distribution, eq. (3) (equal columns share equally:
// A_1 = A_2, delta_1 = delta_2). Requires full row rank (K_t, L, K_e > 0 and K_a or K_ep > 0);
// returns false otherwise.
inline bool allocation_matrix(const Effectiveness& B, Allocation& M) {
  const Eigen::Matrix4d BBt = B * B.transpose();
  Eigen::FullPivLU<Eigen::Matrix4d> lu(BBt);
  if (lu.rank() < 4) return false;
  M = B.transpose() * lu.inverse();
  return true;
}

}  // namespace hongsim::mixer
