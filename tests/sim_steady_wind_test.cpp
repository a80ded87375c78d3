// wind.steady_m_s: the wind the aerodynamic effects see is the parameter (world frame)
// everywhere, plus whatever field the host sets; the effects see exactly that (a steady
// wind is bit-identical to the same wind handed in by the host); 0 0 0 leaves the host's
// field alone.
#include <gtest/gtest.h>

#include <array>
#include <cstring>

#include "sim/hold_weld.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/simulation.h"

namespace hongsim {
namespace {

constexpr double kWind[3] = {1.5, -2.0, 0.5};

ModelPtr with_wind(const char* file, const double* v) {
  ModelPtr m = load_model(bundled_model(file));
  set_param(m.get(), "wind.steady_m_s", {v[0], v[1], v[2]});
  return m;
}

void expect_wind(const Simulation& sim, const double expect[3], const char* what) {
  for (const auto& p : {std::array<double, 3>{0, 0, 0}, std::array<double, 3>{3, -1, 2}}) {
    for (double t : {0.0, 7.5}) {
      double v[3];
      sim.wind().velocity_W(p.data(), t, v);
      for (int i = 0; i < 3; ++i) EXPECT_EQ(v[i], expect[i]) << what << " component " << i;
    }
  }
}

TEST(SimSteadyWind, TheWindSeenIsTheParameterPlusTheHostsField) {
  for (const char* file : {"hong_he.xml", "test_stand.xml"}) {
    Simulation sim(with_wind(file, kWind), file);
    expect_wind(sim, kWind, file);
    UniformWind fan({0.25, 0.5, -1.0});
    sim.set_wind(&fan);
    const double sum[3] = {kWind[0] + 0.25, kWind[1] + 0.5, kWind[2] - 1.0};
    expect_wind(sim, sum, file);
    sim.set_wind(nullptr);
    expect_wind(sim, kWind, file);
  }
  // Bundled: still air, and the host's field is used as it is.
  Simulation still(load_model(bundled_model("hong_he.xml")), "still");
  const double zero[3] = {0, 0, 0};
  expect_wind(still, zero, "bundled");
  UniformWind fan({0.25, 0.5, -1.0});
  still.set_wind(&fan);
  EXPECT_EQ(&still.wind(), &fan);
}

void run_held(Simulation& sim) {
  const double p[3] = {0, 0, 1.5}, q[4] = {0, 1, 0, 0};
  hold_airframe(sim.mutable_model(), sim.data(), p, q);
  for (int i = 0; i < sim.n_rotors(); ++i) sim.set_throttle(i, 0.56);
  for (int j = 0; j < sim.n_elevons(); ++j) sim.set_servo(j, 0.1);
  for (int k = 0; k < 3000; ++k) sim.step();
}

TEST(SimSteadyWind, AerodynamicEffectsSeeExactlyTheParameter) {
  // Rotors, wing, elevons, body aerodynamics, held Hong He at hover throttle.
  Simulation steady(with_wind("hong_he.xml", kWind), "steady");
  Simulation hosted(load_model(bundled_model("hong_he.xml")), "hosted");
  Simulation still(load_model(bundled_model("hong_he.xml")), "still");
  UniformWind same({kWind[0], kWind[1], kWind[2]});
  hosted.set_wind(&same);
  run_held(steady);
  run_held(hosted);
  run_held(still);
  const mjModel* m = steady.model();
  EXPECT_EQ(std::memcmp(steady.data()->qpos, hosted.data()->qpos, sizeof(double) * m->nq), 0);
  EXPECT_EQ(std::memcmp(steady.data()->qvel, hosted.data()->qvel, sizeof(double) * m->nv), 0);
  EXPECT_EQ(std::memcmp(steady.data()->userdata, hosted.data()->userdata, sizeof(double) * m->nuserdata), 0);
  EXPECT_EQ(std::memcmp(steady.data()->xfrc_applied, hosted.data()->xfrc_applied, sizeof(double) * 6 * m->nbody), 0);
  // And it is a wind: the loads differ from still air.
  EXPECT_NE(std::memcmp(steady.data()->xfrc_applied, still.data()->xfrc_applied, sizeof(double) * 6 * m->nbody), 0);
}

}  // namespace
}  // namespace hongsim
