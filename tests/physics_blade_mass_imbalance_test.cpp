// blade_mass_imbalance.delta_kg: rotor 1 blade 1 gains a point mass at its centre of mass.
// Masses: that body and the total by delta, nothing else. Dynamics: the spinning stand rotor
// shakes the load cell once per revolution with delta r_cm omega^2 (r_cm: the blade's centre
// of mass from the shaft), which the balanced rotor does not.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "physics/blade_element_rotor.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/simulation.h"

namespace hongsim {
namespace {

ModelPtr with_imbalance(const char* file, double delta) {
  ModelPtr m = load_model(bundled_model(file));
  set_param(m.get(), "blade_mass_imbalance.delta_kg", {delta});
  return m;
}

TEST(PhysicsBladeMassImbalance, AddsDeltaToRotor1Blade1AndTheTotal) {
  const double delta = 0.003;
  for (const char* file : {"hong_he.xml", "test_stand.xml"}) {
    Simulation nominal(load_model(bundled_model(file)), "nominal");  // com_offset applied alike
    const mjModel* ref = nominal.model();
    Simulation sim(with_imbalance(file, delta), file);
    const mjModel* m = sim.model();
    const int blade = require_id(m, mjOBJ_BODY, "rotor1_blade1");
    for (int b = 0; b < m->nbody; ++b) {
      EXPECT_EQ(m->body_mass[b], ref->body_mass[b] + (b == blade ? delta : 0.0)) << file << " body " << b;
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(m->body_ipos[3 * b + i], ref->body_ipos[3 * b + i]) << file;
        EXPECT_EQ(m->body_inertia[3 * b + i], ref->body_inertia[3 * b + i]) << file;
      }
    }
    EXPECT_NEAR(mj_getTotalmass(m), mj_getTotalmass(ref) + delta, 1e-14) << file;
    // mj_setConst ran: the subtree masses include it.
    EXPECT_NEAR(m->body_subtreemass[require_id(m, mjOBJ_BODY, "rotor1_hub")],
                ref->body_subtreemass[require_id(ref, mjOBJ_BODY, "rotor1_hub")] + delta, 1e-14);
  }
}

struct OncePerRev {
  double amplitude_n;   // |mean((F_x + i F_y) e^{-i theta})| over whole revolutions
  double expected_n;    // delta r_cm omega^2, with the run's mean r_cm and omega
};

OncePerRev spin_and_demodulate(double delta) {
  Simulation sim(with_imbalance("test_stand.xml", delta), "imbalance");
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  const RotorRef& rotor = sim.rotor_aero().rotors()[0];
  const int force = m->sensor_adr[require_id(m, mjOBJ_SENSOR, "load_cell_force")];
  const int blade = rotor.blades[0].body;
  sim.set_throttle(0, 0.5);
  for (int k = 0; k < 12000; ++k) sim.step();  // 1.2 s: steady speed
  const double theta0 = d->qpos[rotor.spin_qpos];
  std::complex<double> sum = 0;
  double omega_sum = 0, r_sum = 0;
  int n = 0;
  while (d->qpos[rotor.spin_qpos] - theta0 < 2 * M_PI * 30) {  // 30 revolutions
    sim.step();
    const double theta = d->qpos[rotor.spin_qpos];
    sum += std::complex<double>(d->sensordata[force], d->sensordata[force + 1]) * std::polar(1.0, -theta);
    omega_sum += d->qvel[rotor.spin_dof];
    const double* c = d->xipos + 3 * blade;
    const double* hub = d->xpos + 3 * rotor.hub_body;
    r_sum += std::hypot(c[0] - hub[0], c[1] - hub[1]);  // shaft along world z on the stand
    ++n;
  }
  const double omega = omega_sum / n, r_cm = r_sum / n;
  return {std::abs(sum) / n, delta * r_cm * omega * omega};
}

TEST(PhysicsBladeMassImbalance, SpinningRotorShakesTheLoadCellOncePerRevolution) {
  const OncePerRev heavy = spin_and_demodulate(0.002);
  const OncePerRev balanced = spin_and_demodulate(0.0);
  std::printf("  blade imbalance 2 g: once-per-rev %.2f N vs delta r omega^2 %.2f N; balanced %.3f N\n",
              heavy.amplitude_n, heavy.expected_n, balanced.amplitude_n);
  EXPECT_GT(heavy.expected_n, 10.0);  // ~2 g at ~7 cm and ~500 rad/s
  EXPECT_NEAR(heavy.amplitude_n / heavy.expected_n, 1.0, 0.2)
      << "amplitude " << heavy.amplitude_n << " N, delta r omega^2 " << heavy.expected_n << " N";
  EXPECT_LT(balanced.amplitude_n, 0.02 * heavy.expected_n) << balanced.amplitude_n;
}

}  // namespace
}  // namespace hongsim
