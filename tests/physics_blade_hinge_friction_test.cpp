// blade_hinge.frictionloss_nm: the bundled value agrees with the blade_hinge class of
// mjcf/rotor.xml, and the parameter sets dof_frictionloss of every blade hinge (4 on
// Hong He, 2 on the stand) at Simulation construction, and of nothing else.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "physics/rotor_geometry.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/simulation.h"

namespace hongsim {
namespace {

std::set<int> blade_hinge_dofs(const mjModel* m) {
  std::set<int> dofs;
  for (const RotorRef& r : find_rotors(m))
    for (const BladeRef& b : r.blades) dofs.insert(b.hinge_dof);
  return dofs;
}

TEST(PhysicsBladeHingeFriction, ParameterAgreesWithTheMjcfClass) {
  for (const char* file : {"hong_he.xml", "test_stand.xml"}) {
    ModelPtr m = load_model(bundled_model(file));
    const double p = param(m.get(), "blade_hinge.frictionloss_nm");
    EXPECT_EQ(p, 1.5e-3) << file;
    for (int dof : blade_hinge_dofs(m.get())) EXPECT_EQ(m->dof_frictionloss[dof], p) << file << " dof " << dof;
    // At the bundled value the simulation's model is the compiled one.
    ModelPtr ref = load_model(bundled_model(file));
    Simulation sim(std::move(m), file);
    for (int i = 0; i < ref->nv; ++i) EXPECT_EQ(sim.model()->dof_frictionloss[i], ref->dof_frictionloss[i]) << file << i;
  }
}

TEST(PhysicsBladeHingeFriction, SetsEveryBladeHingeAndNothingElse) {
  for (const char* file : {"hong_he.xml", "test_stand.xml"}) {
    ModelPtr ref = load_model(bundled_model(file));
    ModelPtr m = load_model(bundled_model(file));
    set_param(m.get(), "blade_hinge.frictionloss_nm", {0.007});
    Simulation sim(std::move(m), file);
    const std::set<int> hinges = blade_hinge_dofs(sim.model());
    EXPECT_EQ(hinges.size(), std::string(file) == "hong_he.xml" ? 4u : 2u);
    for (int i = 0; i < ref->nv; ++i) {
      if (hinges.count(i))
        EXPECT_EQ(sim.model()->dof_frictionloss[i], 0.007) << file << " dof " << i;
      else
        EXPECT_EQ(sim.model()->dof_frictionloss[i], ref->dof_frictionloss[i]) << file << " dof " << i;
    }
  }
  ModelPtr m = load_model(bundled_model("test_stand.xml"));
  EXPECT_THROW(set_param(m.get(), "blade_hinge.frictionloss_nm", {0.03}), std::exception);
}

}  // namespace
}  // namespace hongsim
