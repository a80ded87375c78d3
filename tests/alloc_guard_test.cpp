// No heap allocation inside the physics step loop (DESIGN 3, issue 2 "bench"): counted with
// the test binary's counting allocator (tests/support/alloc_counter.h), which sees global
// operator new and the whole glibc malloc family, including calls from libmujoco.so. A
// mallinfo2() snapshot of the bytes glibc holds is the independent cross-check.
#include <gtest/gtest.h>

#include <vector>

#include "physics/blade_element_rotor.h"
#include "sim/hold_weld.h"
#include "sim/model.h"
#include "sim/simulation.h"
#include "stand/stand_rig.h"
#include "support/alloc_counter.h"

namespace hongsim {
namespace {

using test::AllocationCounts;
using test::CountAllocations;
using test::heap_bytes_in_use;

TEST(AllocGuard, CounterSeesNewAndMalloc) {
  HONGSIM_REQUIRE_ALLOC_COUNTER();
  // And it sees allocations made inside libmujoco (mj_makeData's arena, via posix_memalign).
  ModelPtr m = load_model(bundled_model("test_stand.xml"));
  CountAllocations count;
  mjData* d = mj_makeData(m.get());
  count.stop();
  mj_deleteData(d);
  EXPECT_GE(count.counts().malloc, 1u);
  // A std::vector allocation is seen as operator new.
  CountAllocations count2;
  std::vector<double> v(100);
  asm volatile("" : : "g"(v.data()) : "memory");  // keep the allocation from being elided
  count2.stop();
  EXPECT_EQ(count2.counts().operator_new, 1u);
}

TEST(AllocGuard, HongHeStepLoopDoesNotAllocate) {
  // Both rotors at hover throttle, airframe held in the air, servos moving: every effect of
  // the full model runs in each step.
  Simulation sim(load_model(bundled_model("hong_he.xml")), "hong_he");
  const double p[3] = {0, 0, 1.5}, q[4] = {0, 1, 0, 0};
  hold_airframe(sim.mutable_model(), sim.data(), p, q);
  for (int i = 0; i < sim.n_rotors(); ++i) sim.set_throttle(i, 0.56);
  for (int k = 0; k < 2000; ++k) sim.step();  // warm-up: spin-up, first servo frames
  for (int j = 0; j < sim.n_elevons(); ++j) sim.set_servo(j, 0.1 * (j + 1));

  const std::size_t heap_before = heap_bytes_in_use();
  CountAllocations count;
  for (int k = 0; k < 10000; ++k) sim.step();
  count.stop();
  const std::size_t heap_after = heap_bytes_in_use();
  EXPECT_EQ(count.counts().operator_new, 0u);
  EXPECT_EQ(count.counts().malloc, 0u);
  EXPECT_EQ(heap_after, heap_before);
  // It ran: 1.2 s of simulated time with both rotors spinning.
  EXPECT_NEAR(sim.data()->time, 1.2, 1e-6);
  for (const auto& r : sim.rotor_aero().rotors()) EXPECT_GT(sim.data()->qvel[r.spin_dof], 400.0);
}

TEST(AllocGuard, StandMeasurementDoesNotAllocateAfterWarmUp) {
  // A measurement at a warmed-up throttle: copy of the warm state, settling, averaging over
  // whole revolutions, encoder, estimator and the 1 kHz cyclic law - all allocation-free.
  StandOptions fast;
  fast.spin_up_s = 0.3;
  fast.settle_s = 0.1;
  fast.revolutions = 10;
  StandRig rig(load_model(bundled_model("test_stand.xml")), fast);
  rig.measure({0.56, 0.0, 0.0, 0.0, 0.0});  // warm-up at this throttle
  const std::size_t heap_before = heap_bytes_in_use();
  CountAllocations count;
  const StandMeasurement m = rig.measure({0.56, 0.1, 45.0, 0.0, 0.0});
  count.stop();
  const std::size_t heap_after = heap_bytes_in_use();
  EXPECT_EQ(count.counts().operator_new, 0u);
  EXPECT_EQ(count.counts().malloc, 0u);
  EXPECT_EQ(heap_after, heap_before);
  EXPECT_GT(m.moment_n_m, 0.1);  // a real cyclic measurement ran
}

}  // namespace
}  // namespace hongsim
