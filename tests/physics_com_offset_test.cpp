// com_offset moves the airframe's centre of mass by exactly the parameter (body frame) and
// nothing else: total mass and the other bodies stay; off, the model is untouched.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/model.h"
#include "sim/params.h"
#include "sim/simulation.h"

namespace hongsim {
namespace {

struct Com { double p_W[3]; double mass; };

Com airframe_com(double dx, double dy, double dz, bool enabled) {
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  set_param(m.get(), "com_offset.enabled", {enabled ? 1.0 : 0.0});
  set_param(m.get(), "com_offset.offset_B_m", {dx, dy, dz});
  Simulation sim(std::move(m), "com");
  mj_forward(sim.model(), sim.data());
  const int b = mj_name2id(sim.model(), mjOBJ_BODY, "airframe");
  Com c{};
  for (int i = 0; i < 3; ++i) c.p_W[i] = sim.data()->subtree_com[3 * b + i];
  c.mass = sim.model()->body_subtreemass[b];
  return c;
}

TEST(PhysicsComOffset, MovesTheCentreOfMassByTheOffsetInTheBodyFrame) {
  const Com off = airframe_com(0.004, -0.002, 0.001, false);
  const Com on = airframe_com(0.004, -0.002, 0.001, true);
  const double m_airframe_share = [] {
    ModelPtr m = load_model(bundled_model("hong_he.xml"));
    const int b = mj_name2id(m.get(), mjOBJ_BODY, "airframe");
    return m->body_mass[b] / m->body_subtreemass[b];
  }();
  // Standing pose: body x = world x, body y = world -y, body z = world -z.
  const double expect_W[3] = {0.004, 0.002, -0.001};
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(on.p_W[i] - off.p_W[i], m_airframe_share * expect_W[i], 1e-12) << i;
  EXPECT_EQ(on.mass, off.mass);
}

TEST(PhysicsComOffset, RejectsAnOffsetOutsideItsRange) {
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  EXPECT_THROW(set_param(m.get(), "com_offset.offset_B_m", {0.2, 0, 0}), std::exception);
}

}  // namespace
}  // namespace hongsim
