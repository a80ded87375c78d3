// Model overlays with vector values (src/sim/model_overlay.h), as the gap workflow writes them:
// a list value applies to the model, write_overlay_file -> read_overlay_file round-trips
// bit-exact (scalars and lists), a wrong number of components is refused naming the
// parameter, and a scenario's inline `effects:` (and --set) take a list too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "sim/model.h"
#include "sim/model_overlay.h"
#include "sim/params.h"
#include "sim/scenario.h"
#include "support/error_of.h"
#include "support/expect_contains.h"
#include "support/scratch_dir.h"

namespace hongsim {
namespace {

using testing_support::error_of;
using testing_support::ScratchDir;
using testing_support::slurp;

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

const std::filesystem::path kScenarios = std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios";

TEST(GapOverlay, VectorValueAppliesToTheModel) {
  ScratchDir dir("gap_overlay_apply");
  const auto f = dir.path / "overlay.yaml";
  std::ofstream(f) << "effects: {com_offset: {offset_B_m: [0.004, 0, 0]}}\n";
  const EffectOverlay o = read_overlay_file(f);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_EQ(o.at("com_offset").at("offset_B_m"), (std::vector<double>{0.004, 0, 0}));
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  ASSERT_EQ(param_vector(m.get(), "com_offset.offset_B_m"), (std::vector<double>{-0.002, 0, 0}));
  apply_overlay_file(m.get(), f);
  EXPECT_EQ(param_vector(m.get(), "com_offset.offset_B_m"), (std::vector<double>{0.004, 0, 0}));
  EXPECT_NO_THROW(validate_params(m.get()));
}

TEST(GapOverlay, BlockStyleListsAndScalarsApplyToo) {
  ScratchDir dir("gap_overlay_block");
  const auto f = dir.path / "overlay.yaml";
  std::ofstream(f) << "effects:\n"
                      "  wind:\n"
                      "    steady_m_s:\n"
                      "      - 1.5\n"
                      "      - -0.5\n"
                      "      - 0\n"
                      "  esc_lag:\n"
                      "    tau_s: 0.02\n"
                      "  rotor_thrust_loss: {fraction: [0.1, 0]}\n";
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  apply_overlay_file(m.get(), f);
  EXPECT_EQ(param_vector(m.get(), "wind.steady_m_s"), (std::vector<double>{1.5, -0.5, 0}));
  EXPECT_EQ(param_vector(m.get(), "esc_lag.tau_s"), std::vector<double>{0.02});
  EXPECT_EQ(param_vector(m.get(), "rotor_thrust_loss.fraction"), (std::vector<double>{0.1, 0}));
}

TEST(GapOverlay, WriteReadRoundTripsBitExact) {
  ScratchDir dir("gap_overlay_rt");
  EffectOverlay o;
  o["com_offset"]["offset_B_m"] = {0.0041234567890123456, -1.0 / 3, 2.5e-7};
  o["esc_lag"]["tau_s"] = {0.1 + 0.2};  // 0.30000000000000004
  o["elevon_ground_effect"]["k"] = {M_PI / 7};
  o["elevon_ground_effect"]["h0"] = {0.87};
  o["rotor_thrust_loss"]["fraction"] = {std::nextafter(0.1, 1.0), 0};
  o["imu"]["gyro_bias_rad_s"] = {-1e-300, 1e-17, 0.05};
  const auto f = dir.path / "sub" / "overlay.yaml";
  std::filesystem::create_directories(f.parent_path());
  write_overlay_file(f, o, "fitted by a test\nsecond line");
  const std::string text = slurp(f);
  EXPECT_EQ(text.rfind("# fitted by a test\n# second line\n", 0), 0u) << text;
  const EffectOverlay back = read_overlay_file(f);
  ASSERT_EQ(back.size(), o.size());
  for (const auto& [effect, params] : o) {
    ASSERT_TRUE(back.count(effect)) << effect;
    ASSERT_EQ(back.at(effect).size(), params.size()) << effect;
    for (const auto& [key, values] : params)
      EXPECT_TRUE(same_bits(back.at(effect).at(key), values)) << effect << "." << key << " in\n" << text;
  }
  // A one-component vector parameter is written as a scalar, and reads back as one value.
  EXPECT_EQ(back.at("esc_lag").at("tau_s").size(), 1u);
  // Writing what was read writes the same bytes.
  write_overlay_file(dir.path / "again.yaml", back, "fitted by a test\nsecond line");
  EXPECT_EQ(slurp(dir.path / "again.yaml"), text);
}

// An empty overlay (synth's null case, gap's "none" verdict) is written so that it reads back
// and applies as nothing.
TEST(GapOverlay, EmptyOverlayRoundTrips) {
  ScratchDir dir("gap_overlay_empty");
  const auto f = dir.path / "overlay.yaml";
  write_overlay_file(f, EffectOverlay{}, "no effect named: the overlay is empty");
  EffectOverlay back{{"x", {}}};
  ASSERT_EQ(error_of([&] { back = read_overlay_file(f); }), "") << slurp(f);
  EXPECT_TRUE(back.empty());
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  EXPECT_NO_THROW(apply_overlay_file(m.get(), f));
}

TEST(GapOverlay, WrongNumberOfComponentsIsRefusedNamingTheParameter) {
  ScratchDir dir("gap_overlay_wrong");
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  const auto f = dir.path / "overlay.yaml";
  std::ofstream(f) << "effects: {com_offset: {offset_B_m: [0.004, 0]}}\n";
  std::string e = error_of([&] { apply_overlay_file(m.get(), f); });
  EXPECT_CONTAINS(e, "com_offset.offset_B_m");
  EXPECT_CONTAINS(e, "overlay.yaml");
  EXPECT_CONTAINS(e, "3");
  std::ofstream(f) << "effects: {esc_lag: {tau_s: [0.01, 0.02]}}\n";
  e = error_of([&] { apply_overlay_file(m.get(), f); });
  EXPECT_CONTAINS(e, "esc_lag.tau_s");
  // The model is unchanged where the overlay was refused.
  EXPECT_EQ(param_vector(m.get(), "com_offset.offset_B_m"), (std::vector<double>{-0.002, 0, 0}));
  // A list of non-numbers and an empty list are refused, naming the parameter.
  std::ofstream(f) << "effects: {com_offset: {offset_B_m: [a, b, c]}}\n";
  EXPECT_CONTAINS(error_of([&] { read_overlay_file(f); }), "com_offset.offset_B_m");
  std::ofstream(f) << "effects: {com_offset: {offset_B_m: []}}\n";
  EXPECT_CONTAINS(error_of([&] { read_overlay_file(f); }), "com_offset.offset_B_m");
  // Out of the catalogue's range, per component.
  std::ofstream(f) << "effects: {com_offset: {offset_B_m: [0, 0, 0.5]}}\n";
  EXPECT_CONTAINS(error_of([&] { apply_overlay_file(m.get(), f); }), "com_offset.offset_B_m");
}

TEST(GapOverlay, ScenarioInlineEffectsAcceptAList) {
  ScratchDir dir("gap_overlay_scenario");
  const auto f = dir.path / "scenario.yaml";
  std::ofstream(f) << "base: [" << (kScenarios / "hover_sea.yaml").string() << "]\n"
                   << "name: inline_list\n"
                   << "effects:\n"
                   << "  com_offset: {offset_B_m: [0.004, 0, -0.001]}\n"
                   << "  esc_lag: {tau_s: 0.01}\n";
  const Scenario s = load_scenario(f);
  EXPECT_EQ(s.effects.at("com_offset").at("offset_B_m"), (std::vector<double>{0.004, 0, -0.001}));
  EXPECT_EQ(s.effects.at("esc_lag").at("tau_s"), std::vector<double>{0.01});
  ModelPtr m = load_model(s.model);
  apply_overlay(m.get(), s.effects, "scenario effects");
  EXPECT_EQ(param_vector(m.get(), "com_offset.offset_B_m"), (std::vector<double>{0.004, 0, -0.001}));

  // --set with a list value too.
  const Scenario t = load_scenario(kScenarios / "hover_sea.yaml", {"effects.com_offset.offset_B_m=[0.003, 0, 0]"});
  EXPECT_EQ(t.effects.at("com_offset").at("offset_B_m"), (std::vector<double>{0.003, 0, 0}));
}

}  // namespace
}  // namespace hongsim
