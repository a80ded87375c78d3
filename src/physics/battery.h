#pragma once
// LiPo pack (6S 2600 mAh on Hong He): open-circuit voltage from a state-of-charge table,
// an ohmic internal resistance (the voltage sag the ESCs see) and coulomb counting.
// Polarisation (RC) dynamics and temperature are not modelled: at the 4-20 A this
// aircraft draws from a 35C pack they are second order to the ohmic sag.
//
// Parameters mirror the MJCF <custom> names battery.* (mjcf/powertrain.xml). All dynamic
// state is in BatteryState so the MuJoCo glue can keep it in mjData->userdata.
#include <array>
#include <cstddef>

namespace hongsim {

inline constexpr std::size_t kBatteryOcvTableMax = 16;

// Parameters; the defaults mirror mjcf/powertrain.xml, which the model loader overrides.
struct BatteryParams {
  int cells = 6;                          // in series
  double capacity_ah = 2.6;
  double internal_resistance_ohm = 0.025;  // whole pack incl. connectors and leads
  double initial_soc = 0.85;
  // Per-cell open-circuit voltage vs state of charge; the first ocv_count entries are used.
  // Fixed capacity so lookups never allocate.
  std::size_t ocv_count = 12;
  std::array<double, kBatteryOcvTableMax> ocv_soc{0.0, 0.05, 0.1, 0.2, 0.3, 0.4,
                                                  0.5, 0.6,  0.7, 0.8, 0.9, 1.0};
  std::array<double, kBatteryOcvTableMax> ocv_cell_v{3.27, 3.61, 3.69, 3.73, 3.77, 3.79,
                                                     3.82, 3.87, 3.92, 4.00, 4.08, 4.20};

  // Copies an OCV table (e.g. two MJCF numerics); throws std::invalid_argument if the
  // sizes differ or exceed kBatteryOcvTableMax. Call validate() afterwards.
  void set_ocv_table(const double* soc, std::size_t n_soc, const double* cell_v,
                     std::size_t n_cell_v);

  // Throws std::invalid_argument naming the first bad parameter: cells >= 1, capacity > 0,
  // resistance >= 0 (0 = ideal source), initial_soc in [0,1], a table of 2..16 points with
  // SOC strictly increasing within [0,1] and cell voltages positive and strictly increasing.
  void validate() const;
};

struct BatteryState {
  double soc = 1.0;        // state of charge 0..1
  double current_a = 0.0;  // last total current drawn (positive = discharge)
};

BatteryState battery_initial_state(const BatteryParams& p);

// Per-cell OCV at soc: linear interpolation of the table, held at its end values outside it.
double battery_cell_ocv(const BatteryParams& p, double soc);

// Terminal voltage = cells·OCV(soc) − R·I for a total current I (negative = charging).
double battery_terminal_voltage(const BatteryParams& p, const BatteryState& s, double current_a);

// Coulomb counting over dt: soc −= I·dt/(3600·C); soc clamped to [0,1]; records I.
void battery_step(const BatteryParams& p, BatteryState& s, double current_a, double dt);

}  // namespace hongsim
