// LiPo pack: ohmic sag, OCV table interpolation, coulomb counting, validation.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "physics/battery.h"

namespace hongsim {
namespace {

TEST(PhysicsBattery, SagIsRTimesIExactly) {
  BatteryParams p;
  p.validate();
  const BatteryState s = battery_initial_state(p);
  const double v_open = battery_terminal_voltage(p, s, 0.0);
  EXPECT_DOUBLE_EQ(v_open, 6 * battery_cell_ocv(p, 0.85));
  for (double i : {12.0, 45.0, -8.0}) {
    EXPECT_NEAR(v_open - battery_terminal_voltage(p, s, i), p.internal_resistance_ohm * i, 1e-12);
  }
}

TEST(PhysicsBattery, OcvInterpolationAtTablePointsAndMidpoints) {
  BatteryParams p;
  for (std::size_t k = 0; k < p.ocv_count; ++k) {
    EXPECT_DOUBLE_EQ(battery_cell_ocv(p, p.ocv_soc[k]), p.ocv_cell_v[k]) << "point " << k;
    if (k + 1 < p.ocv_count) {
      const double mid = 0.5 * (p.ocv_soc[k] + p.ocv_soc[k + 1]);
      EXPECT_NEAR(battery_cell_ocv(p, mid), 0.5 * (p.ocv_cell_v[k] + p.ocv_cell_v[k + 1]), 1e-12)
          << "midpoint " << k;
    }
  }
  // Held at the end values outside the table.
  EXPECT_DOUBLE_EQ(battery_cell_ocv(p, -0.1), 3.27);
  EXPECT_DOUBLE_EQ(battery_cell_ocv(p, 1.3), 4.20);
  // Full 6S pack: 25.2 V.
  EXPECT_NEAR(battery_terminal_voltage(p, BatteryState{1.0, 0.0}, 0.0), 25.2, 1e-12);
}

TEST(PhysicsBattery, CoulombCounting) {
  // 2.6 A for 360 s = 0.26 Ah = 0.1 of 2.6 Ah.
  BatteryParams p;
  BatteryState s = battery_initial_state(p);
  const double dt = 1e-3;
  for (int k = 0; k < 360000; ++k) battery_step(p, s, 2.6, dt);
  EXPECT_NEAR(s.soc, 0.75, 1e-9);
  EXPECT_DOUBLE_EQ(s.current_a, 2.6);
  // Charging (regeneration) raises the SOC.
  battery_step(p, s, -26.0, 36.0);
  EXPECT_NEAR(s.soc, 0.85, 1e-9);
}

TEST(PhysicsBattery, SocClampedToUnitInterval) {
  BatteryParams p;
  BatteryState s{0.01, 0.0};
  battery_step(p, s, 100.0, 3600.0);
  EXPECT_DOUBLE_EQ(s.soc, 0.0);
  BatteryState f{0.99, 0.0};
  battery_step(p, f, -100.0, 3600.0);
  EXPECT_DOUBLE_EQ(f.soc, 1.0);
}

TEST(PhysicsBattery, SetOcvTableFromArrays) {
  BatteryParams p;
  const double soc[] = {0.0, 0.5, 1.0};
  const double v[] = {3.3, 3.8, 4.2};
  p.set_ocv_table(soc, 3, v, 3);
  EXPECT_NO_THROW(p.validate());
  EXPECT_NEAR(battery_cell_ocv(p, 0.75), 4.0, 1e-12);
  EXPECT_THROW(p.set_ocv_table(soc, 3, v, 2), std::invalid_argument);
  double big[17] = {};
  EXPECT_THROW(p.set_ocv_table(big, 17, big, 17), std::invalid_argument);
}

TEST(PhysicsBattery, ValidateRejectsBadParameters) {
  auto message = [](const BatteryParams& p) {
    try {
      p.validate();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  BatteryParams p;
  EXPECT_EQ(message(p), "");
  BatteryParams soc = p;
  soc.initial_soc = 1.2;
  EXPECT_NE(message(soc).find("initial_soc = 1.2"), std::string::npos) << message(soc);
  BatteryParams order = p;
  order.ocv_soc[4] = 0.1;  // not increasing
  EXPECT_NE(message(order).find("ocv_soc[4]"), std::string::npos) << message(order);
  BatteryParams volts = p;
  volts.ocv_cell_v[3] = 3.5;  // below ocv_cell_v[2]
  EXPECT_NE(message(volts).find("ocv_cell_v[3]"), std::string::npos) << message(volts);
  BatteryParams range = p;
  range.ocv_soc[11] = 1.1;
  EXPECT_NE(message(range).find("ocv_soc[11]"), std::string::npos) << message(range);
  BatteryParams cells = p;
  cells.cells = 0;
  EXPECT_NE(message(cells).find("cells = 0"), std::string::npos) << message(cells);
  BatteryParams cap = p;
  cap.capacity_ah = 0.0;
  EXPECT_NE(message(cap).find("capacity_ah"), std::string::npos) << message(cap);
  BatteryParams tiny = p;
  tiny.ocv_count = 1;
  EXPECT_NE(message(tiny).find("ocv_count"), std::string::npos) << message(tiny);
}

}  // namespace
}  // namespace hongsim
