// FlightRig: a scenario's mixer takes K_a and gamma0 from a `hongsim stand` result
// (mixer_from_stand), the scenario's own `mixer:` keys still win, and a file that is not a
// stand result is a clear error.
#include <gtest/gtest.h>

#include <fstream>

#include "sim/flight_rig.h"
#include "sim/model.h"
#include "support/scratch_dir.h"

namespace hongsim {
namespace {

std::filesystem::path hover_sea() { return std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / "hover_sea.yaml"; }

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

TEST(SimFlightRig, MixerTakesKaAndGammaFromTheStandNearestHover) {
  testing_support::ScratchDir dir("rig_stand");
  const auto stand = dir.path / "stand.json";
  write(stand, R"({"hover": {"throttle": 0.56},
                   "throttles": [{"throttle": 0.46, "K_a_Nm": 3.8, "gamma0_deg": 53.0},
                                 {"throttle": 0.55, "K_a_Nm": 4.2, "gamma0_deg": 44.0},
                                 {"throttle": 0.64, "K_a_Nm": 5.1, "gamma0_deg": 47.0}]})");
  const FlightRig rig(load_scenario(hover_sea(), {"mixer_from_stand=" + stand.string()}), 1);
  EXPECT_DOUBLE_EQ(rig.mixer_config().at("K_a"), 4.2);
  EXPECT_DOUBLE_EQ(rig.mixer_config().at("gamma0_deg"), 44.0);
  const FlightRig pinned(load_scenario(hover_sea(), {"mixer_from_stand=" + stand.string(), "mixer.K_a=6.0"}), 1);
  EXPECT_DOUBLE_EQ(pinned.mixer_config().at("K_a"), 6.0);
  EXPECT_DOUBLE_EQ(pinned.mixer_config().at("gamma0_deg"), 44.0);
}

TEST(SimFlightRig, NotAStandResultIsAnError) {
  testing_support::ScratchDir dir("rig_bad_stand");
  const auto bad = dir.path / "stand.json";
  write(bad, R"({"hover": {"throttle": 0.56}, "throttles": [{"throttle": 0.55}]})");
  try {
    FlightRig rig(load_scenario(hover_sea(), {"mixer_from_stand=" + bad.string()}), 1);
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("K_a_Nm"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_scenario(hover_sea(), {"mixer_from_stand=" + (dir.path / "missing.json").string()}),
               std::runtime_error);
}

}  // namespace
}  // namespace hongsim
