#include "stand/rotor_modes.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "physics/blade_flap.h"
#include "physics/rotor_geometry.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/simulation.h"

namespace hongsim {
namespace {

constexpr std::size_t kBladesPerRotor = sizeof(RotorRef::blades) / sizeof(BladeRef);

// One coordinate of the linearization's state, with its finite-difference step.
struct Coordinate {
  enum Kind { qpos, qvel, userdata } kind;
  int index;
  double step;   // finite-difference step
  double unit;   // what counts as a small motion (participations are compared in it)
  std::string group;  // hinge | hub | flap | motor_esc | induced_inflow | battery | esc_lag
};

double& value(mjData* d, const Coordinate& c) {
  switch (c.kind) {
    case Coordinate::qpos: return d->qpos[c.index];
    case Coordinate::qvel: return d->qvel[c.index];
    default: return d->userdata[c.index];
  }
}

// Participation units: 0.01 rad of hinge angle, 1 % of the speed for every rate, 1 % of a
// userdata state's value.
std::vector<Coordinate> coordinates(const Simulation& sim, const RotorRef& rotor) {
  const mjData* d = sim.data();
  const double omega = std::fabs(d->qvel[rotor.spin_dof]);
  std::vector<Coordinate> x;
  for (const BladeRef& b : rotor.blades) x.push_back({Coordinate::qpos, b.hinge_qpos, 1e-4, 0.01, "hinge"});
  for (const BladeRef& b : rotor.blades) x.push_back({Coordinate::qvel, b.hinge_dof, 1e-2, 0.01 * omega, "hinge"});
  x.push_back({Coordinate::qvel, rotor.spin_dof, 0.05, 0.01 * omega, "hub"});
  const int n_rotors = sim.n_rotors();
  for (const auto& slot : sim.layout().slots()) {
    // The motor's slots per rotor: 3 states, then the command's delay line (constant here).
    const bool motor = slot.owner == "motor_esc";
    if (!motor && slot.owner != "induced_inflow" && slot.owner != "battery" && slot.owner != "esc_lag") continue;
    const int stride = motor ? slot.size / n_rotors : 1;
    // A slot's states share its largest value as their scale (the inflow's first harmonics are
    // zero in axial flow, their unit is the mean inflow's).
    double size = 1e-2;
    for (int k = 0; k < slot.size; ++k) size = std::max(size, std::fabs(d->userdata[slot.offset + k]));
    for (int k = 0; k < slot.size; ++k) {
      if (motor && k % stride >= 3) continue;
      x.push_back({Coordinate::userdata, slot.offset + k, 1e-4 * size, 0.01 * size, slot.owner});
    }
  }
  // Flap-compliant blades (physics/blade_flap.h): their flap hinges, after everything else.
  const mjModel* m = sim.model();
  for (int k = 0; k < static_cast<int>(kBladesPerRotor); ++k)
    if (const int j = blade_flap_joint(m, rotor.index, k); j >= 0) {
      x.push_back({Coordinate::qpos, m->jnt_qposadr[j], 1e-4, 0.01, "flap"});
      x.push_back({Coordinate::qvel, m->jnt_dofadr[j], 1e-2, 0.01 * omega, "flap"});
    }
  return x;
}

Eigen::VectorXd read_state(mjData* d, const std::vector<Coordinate>& x) {
  Eigen::VectorXd v(x.size());
  for (std::size_t j = 0; j < x.size(); ++j) v[j] = value(d, x[j]);
  return v;
}

}  // namespace

RotorModes rotor_modes(ModelPtr model, double throttle, double speed_rad_s, const RotorModesOptions& o) {
  mjModel* m = model.get();
  RotorModes out{};
  out.throttle = throttle;
  if (!o.aerodynamics) set_param(m, "blade_element.enabled", {0});
  if (!o.motor) set_param(m, "motor_esc.enabled", {0});
  if (!o.hinge_friction) set_param(m, "blade_hinge.frictionloss_nm", {0});
  out.with.push_back("mechanics");
  if (o.aerodynamics) out.with.push_back("aerodynamics");
  out.with.push_back(o.motor ? "motor" : o.drive_torque_n_m != 0 ? "torque_source" : "free_hub");
  if (o.hinge_friction) out.with.push_back("hinge_friction");

  Simulation sim(std::move(model), "rotor modes");
  const RotorRef rotor = find_rotors(sim.model()).at(0);
  bool sticking = false;
  for (const BladeRef& b : rotor.blades) sticking = sticking || sim.model()->dof_frictionloss[b.hinge_dof] > 0;
  mjData* d = sim.data();
  const double dt = sim.model()->opt.timestep;
  if (o.motor) {
    sim.set_throttle(0, throttle);
  } else {
    if (!(speed_rad_s > 0)) throw std::invalid_argument("rotor_modes: a hub without its motor needs a speed");
    // The motor's actuator holds the drive torque: with the motor effect off nothing writes it.
    // The speed settles where the rotor's drag torque balances it (stable: drag grows with speed).
    d->qvel[rotor.spin_dof] = rotor.spin_sign * speed_rad_s;
    d->ctrl[rotor.motor_actuator] = o.drive_torque_n_m;
  }
  for (int k = 0, n = static_cast<int>(o.settle_s / dt); k < n; ++k) sim.step();
  const double omega = std::fabs(d->qvel[rotor.spin_dof]);
  if (!(omega > 1)) throw std::runtime_error("rotor_modes: the rotor is not spinning");
  out.speed_rad_s = omega;
  out.drive_torque_n_m = d->ctrl[rotor.motor_actuator];

  const int steps = std::max(1, static_cast<int>(std::lround(2 * M_PI / omega / 12 / dt)));
  out.h_s = steps * dt;
  const std::vector<Coordinate> x = coordinates(sim, rotor);
  const int n = static_cast<int>(x.size());
  DataPtr start(mj_makeData(sim.model()));
  mj_copyData(start.get(), sim.model(), d);
  auto run_from = [&](int j, double delta) {
    mj_copyData(d, sim.model(), start.get());
    if (j >= 0) value(d, x[j]) += delta;
    for (int k = 0; k < steps; ++k) sim.step();
    return read_state(d, x);
  };
  const Eigen::VectorXd x0 = run_from(-1, 0);
  {
    const Eigen::VectorXd s = read_state(start.get(), x);
    double drift = 0;
    for (int j = 0; j < n; ++j)
      if (x[j].kind == Coordinate::qvel && x[j].group == "hinge") drift = std::max(drift, std::fabs(x0[j] - s[j]));
    out.equilibrium_drift = drift;
  }
  Eigen::MatrixXd phi(n, n);
  for (int j = 0; j < n; ++j) phi.col(j) = (run_from(j, x[j].step) - run_from(j, -x[j].step)) / (2 * x[j].step);
  mj_copyData(d, sim.model(), start.get());

  // In units of each coordinate's step, so participations compare across kinds.
  Eigen::MatrixXd scaled = phi;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) scaled(i, j) *= x[j].step / x[i].step;
  Eigen::EigenSolver<Eigen::MatrixXd> eig(scaled);
  // The sense in which each blade's hinge coordinate turns the blade about the shaft (+1 or -1):
  // the mirrored skew hinges need not share it.
  double hinge_sense[kBladesPerRotor];
  {
    const double* shaft = start->xaxis + 3 * sim.model()->dof_jntid[rotor.spin_dof];
    for (std::size_t b = 0; b < kBladesPerRotor; ++b) {
      const double* axis = start->xaxis + 3 * sim.model()->dof_jntid[rotor.blades[b].hinge_dof];
      hinge_sense[b] = axis[0] * shaft[0] + axis[1] * shaft[1] + axis[2] * shaft[2] >= 0 ? 1.0 : -1.0;
    }
  }
  for (int k = 0; k < n; ++k) {
    const std::complex<double> mu = eig.eigenvalues()[k];
    if (std::abs(mu) < 1e-9 || mu.imag() < 0) continue;  // a deadbeat state; one of each pair
    const std::complex<double> lambda = std::log(mu) / out.h_s;
    const Eigen::VectorXcd v = eig.eigenvectors().col(k);
    double total = 0;
    std::map<std::string, double> groups;
    for (int i = 0; i < n; ++i) {
      const double p = std::norm(v[i] * x[i].step / x[i].unit);
      groups[x[i].group] += p;
      total += p;
    }
    const double share_hinge = groups["hinge"] / total, share_hub = groups["hub"] / total;
    RotorMode mode;
    mode.lambda_re = lambda.real();
    mode.lambda_im = lambda.imag();
    mode.per_rev = lambda.imag() / omega;
    mode.damping_ratio = -lambda.real() / std::abs(lambda);
    mode.time_constant_s = lambda.real() < 0 ? -1 / lambda.real() : std::numeric_limits<double>::infinity();
    // A lag mode moves the hinges: collective where both blades swing the same way about the
    // shaft (it reacts on the hub), differential where they swing against each other. Told
    // apart by the hinge rates' sum and difference, each taken in the sense its hinge axis
    // turns about the shaft. (Whether the hub moved was the test until session 13; with
    // flap-compliant blades the differential mode moves the hub a little, through the flap.)
    std::complex<double> same = 0, against = 0;
    for (std::size_t b = 0; b < kBladesPerRotor; ++b) {
      const std::complex<double> rate = v[kBladesPerRotor + b] * hinge_sense[b];
      same += rate;
      against += b == 0 ? rate : -rate;
    }
    if (groups["flap"] > groups["hinge"] && groups["flap"] > 0.1 * total) {
      mode.name = "flap";
    } else if (mode.per_rev > 0.02 && share_hinge > 1e-4) {
      mode.name = std::abs(same) >= std::abs(against) ? "lag_collective" : "lag_differential";
      // A perturbed hinge with dry friction sticks; what moves is MuJoCo's soft friction
      // constraint relaxing (its solref time constant, 0.02 s by default), not a lag mode.
      if (sticking) mode.name = "hinge_stuck";
    } else if (share_hinge + share_hub > 0.5) {
      mode.name = share_hinge > share_hub ? "lag_overdamped" : "hub_speed";
    } else {
      std::string best = "other";
      double best_p = 0;
      for (const auto& [g, p] : groups)
        if (p > best_p) { best_p = p; best = g; }
      mode.name = best == "motor_esc" ? "motor_current" : best == "induced_inflow" ? "inflow" : best;
    }
    out.modes.push_back(mode);
  }
  std::sort(out.modes.begin(), out.modes.end(), [](const RotorMode& a, const RotorMode& b) {
    if ((a.per_rev > 0) != (b.per_rev > 0)) return a.per_rev > 0;
    return a.per_rev > 0 ? a.per_rev < b.per_rev : a.time_constant_s > b.time_constant_s;
  });
  return out;
}

}  // namespace hongsim
