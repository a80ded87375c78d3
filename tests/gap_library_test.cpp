// The effect library (gap/library.yaml, src/gap/effect_library.h): the bundled file holds the
// issue-12 entries with their contract keys; every `absent` is what the bundled model carries
// (except elevon_ground_effect.k: the model carries the paper's effect at k = 1, the nominal
// model of the flagship case switches it off); every experiment loads as a scenario; and bad
// libraries are refused with a message naming the file and the problem.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>

#include "gap/effect_library.h"
#include "gap/stand_protocol.h"
#include "sim/model.h"
#include "sim/params.h"
#include "sim/scenario.h"
#include "support/error_of.h"
#include "support/expect_contains.h"
#include "support/scratch_dir.h"

namespace hongsim::gap {
namespace {

using testing_support::error_of;
using testing_support::ScratchDir;

// The issue's table: name -> {key, components}.
const std::map<std::string, std::vector<std::pair<std::string, int>>>& contract() {
  static const std::map<std::string, std::vector<std::pair<std::string, int>>> c = {
      {"esc_lag", {{"esc_lag.tau_s", 1}}},
      {"encoder_delay", {{"encoder.filter_delay_s", 1}}},
      {"encoder_offset", {{"encoder.offset_residual_deg", 1}}},
      {"com_offset", {{"com_offset.offset_B_m", 3}}},
      {"hinge_friction", {{"blade_hinge.frictionloss_nm", 1}}},
      {"blade_mass_imbalance", {{"blade_mass_imbalance.delta_kg", 1}}},
      {"rotor_thrust_loss", {{"rotor_thrust_loss.fraction", 2}}},
      {"battery_resistance", {{"battery.internal_resistance_ohm", 1}}},
      {"elevon_ground_effect", {{"elevon_ground_effect.k", 1}, {"elevon_ground_effect.h0", 1}}},
      {"servo_rate_limit", {{"servo.rate_limit_deg_s", 1}}},
      {"servo_backlash", {{"servo.deadband_deg", 1}}},
      {"gyro_bias", {{"imu.gyro_bias_rad_s", 3}}},
      {"steady_wind", {{"wind.steady_m_s", 3}}},
      {"mass_error", {{"mass_error.delta_kg", 1}}},
  };
  return c;
}

TEST(GapLibrary, BundledLibraryHoldsTheIssueEntries) {
  const EffectLibrary lib = load_library(bundled_library_path());
  EXPECT_GE(lib.entries.size(), 14u);
  std::set<std::string> names;
  for (const auto& e : lib.entries) names.insert(e.name);
  EXPECT_EQ(names.size(), lib.entries.size());
  for (const auto& [name, keys] : contract()) {
    ASSERT_TRUE(names.count(name)) << "no entry " << name;
    const LibraryEntry& e = lib.entry(name);
    ASSERT_EQ(e.parameters.size(), keys.size()) << name;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      EXPECT_EQ(e.parameters[i].key, keys[i].first) << name;
      EXPECT_EQ(e.parameters[i].size(), keys[i].second) << keys[i].first;
    }
    EXPECT_FALSE(e.description.empty()) << name;
    EXPECT_FALSE(e.source.empty()) << name;
    EXPECT_FALSE(e.experiments.empty()) << name;
    EXPECT_GT(e.fitted_size(), 0) << name;
  }
  EXPECT_THROW(lib.entry("flux_capacitor"), std::runtime_error);
  EXPECT_CONTAINS(error_of([&] { lib.entry("flux_capacitor"); }), "flux_capacitor");
}

TEST(GapLibrary, RangesLieInsideTheCatalogueAndHoldTheAbsentValue) {
  const EffectLibrary lib = load_library(bundled_library_path());
  for (const auto& e : lib.entries)
    for (const auto& p : e.parameters) {
      const ParamSpec* spec = find_param_spec(p.key);
      ASSERT_NE(spec, nullptr) << p.key;
      EXPECT_LT(p.lo, p.hi) << p.key;
      EXPECT_GE(p.lo, spec->min) << p.key;
      EXPECT_LE(p.hi, spec->max) << p.key;
      for (double a : p.absent) {
        EXPECT_GE(a, p.lo) << p.key;
        EXPECT_LE(a, p.hi) << p.key;
      }
    }
}

TEST(GapLibrary, AbsentIsTheBundledModelsValueExceptElevonGroundEffectK) {
  const EffectLibrary lib = load_library(bundled_library_path());
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  int checked = 0;
  for (const auto& e : lib.entries)
    for (const auto& p : e.parameters) {
      const std::vector<double> model = param_vector(m.get(), p.key);
      if (p.key == "elevon_ground_effect.k") {
        // The paper's story: the bundled model carries the effect at full strength, the
        // library's absent value (the nominal model of the flagship case) switches it off.
        EXPECT_EQ(model, std::vector<double>{1.0});
        EXPECT_EQ(p.absent, std::vector<double>{0.0});
        continue;
      }
      EXPECT_EQ(p.absent, model) << p.key;
      ++checked;
    }
  EXPECT_GE(checked, 14);
}

TEST(GapLibrary, EntryOverlayAndAbsentValuesFollowTheFittedComponents) {
  const EffectLibrary lib = load_library(bundled_library_path());
  const LibraryEntry& ge = lib.entry("elevon_ground_effect");
  EXPECT_EQ(ge.fitted_size(), 1);  // h0 is held
  EXPECT_EQ(absent_values(ge), std::vector<double>{0.0});
  EffectOverlay o = entry_overlay(ge, {0.6});
  EXPECT_EQ(o["elevon_ground_effect"]["k"], std::vector<double>{0.6});
  const LibraryEntry& com = lib.entry("com_offset");
  EXPECT_EQ(absent_values(com), (std::vector<double>{-0.002, 0, 0}));
  o = entry_overlay(com, {0.004, 0, -0.001});
  EXPECT_EQ(o["com_offset"]["offset_B_m"], (std::vector<double>{0.004, 0, -0.001}));
  EXPECT_CONTAINS(error_of([&] { entry_overlay(com, {0.004}); }), "com_offset");
  // `components: [2]`: the centre of mass along z alone, x and y held at their absent values.
  const LibraryEntry& com_z = lib.entry("com_offset_z");
  EXPECT_EQ(com_z.fitted_size(), 1);
  EXPECT_EQ(absent_values(com_z), std::vector<double>{0.0});
  o = entry_overlay(com_z, {0.015});
  EXPECT_EQ(o["com_offset"]["offset_B_m"], (std::vector<double>{-0.002, 0, 0.015}));
  // Every entry's overlay at its absent values applies to the bundled model.
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  for (const auto& e : lib.entries)
    EXPECT_NO_THROW(apply_overlay(m.get(), entry_overlay(e, absent_values(e)), e.name)) << e.name;
}

TEST(GapLibrary, EveryExperimentLoadsAsAScenarioOrAStandProtocol) {
  const EffectLibrary lib = load_library(bundled_library_path());
  std::set<std::string> files;
  for (const auto& e : lib.entries) files.insert(e.experiments.begin(), e.experiments.end());
  int stand = 0;
  for (const auto& f : files) {
    const auto path = std::filesystem::path(HONGSIM_SOURCE_DIR) / "scenarios" / f;
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    if (is_stand_experiment(f)) {
      ++stand;
      EXPECT_NO_THROW(load_stand_protocol(path)) << f;
    } else {
      EXPECT_NO_THROW(load_scenario(path)) << f;
    }
  }
  EXPECT_GE(stand, 1);  // the stand-side entries hide on a stand protocol first
}

// A minimal valid library with `entry_text` spliced into its one entry.
std::string library_text(const std::string& parameter = "{key: esc_lag.tau_s, absent: 0, range: [0, 0.06]}",
                         const std::string& extra = "", const std::string& name = "esc_lag") {
  return "entries:\n"
         "  - name: " + name + "\n"
         "    description: throttle lag\n"
         "    source: a test\n"
         "    parameters:\n"
         "      - " + parameter + "\n"
         "    experiments: [gap/ident_hover_sea.yaml]\n" + extra;
}

struct GapLibraryBad : ::testing::Test {
  ScratchDir dir{"gap_library_bad"};
  std::string error(const std::string& text) {
    const auto p = dir.path / "library.yaml";
    std::ofstream(p) << text;
    const std::string e = error_of([&] { load_library(p); });
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    if (!e.empty()) {
      EXPECT_CONTAINS(e, "library.yaml");
    }
    return e;
  }
};

TEST_F(GapLibraryBad, TheMinimalLibraryIsValid) {
  EXPECT_EQ(error(library_text()), "");
  const EffectLibrary lib = load_library(dir.path / "library.yaml");
  ASSERT_EQ(lib.entries.size(), 1u);
  EXPECT_EQ(lib.entries[0].parameters[0].lo, 0.0);
  EXPECT_EQ(lib.entries[0].parameters[0].hi, 0.06);
}

TEST_F(GapLibraryBad, UnknownKey) {
  std::string e = error(library_text("{key: esc_lag.tau_s, absent: 0, range: [0, 0.06]}", "    colour: red\n"));
  EXPECT_CONTAINS(e, "unknown key 'colour'");
  e = error(library_text("{key: esc_lag.tau_s, absent: 0, range: [0, 0.06], fitted: false}"));
  EXPECT_CONTAINS(e, "unknown key 'fitted'");
  e = error(library_text() + "version: 2\n");
  EXPECT_CONTAINS(e, "unknown key 'version'");
}

TEST_F(GapLibraryBad, ParameterNotInTheCatalogue) {
  const std::string e = error(library_text("{key: esc_lag.tau_ms, absent: 0, range: [0, 0.06]}"));
  EXPECT_CONTAINS(e, "esc_lag.tau_ms");
  EXPECT_CONTAINS(e, "not a parameter");
}

TEST_F(GapLibraryBad, RangeOutsideTheCatalogue) {
  const ParamSpec* spec = find_param_spec("esc_lag.tau_s");
  ASSERT_NE(spec, nullptr);
  std::string e = error(library_text("{key: esc_lag.tau_s, absent: 0, range: [0, 0.5]}"));
  EXPECT_CONTAINS(e, "esc_lag.tau_s");
  EXPECT_CONTAINS(e, "range");
  e = error(library_text("{key: esc_lag.tau_s, absent: 0, range: [-0.01, 0.06]}"));
  EXPECT_CONTAINS(e, "range");
  e = error(library_text("{key: esc_lag.tau_s, absent: 0, range: [0.06, 0]}"));  // empty
  EXPECT_CONTAINS(e, "range");
  e = error(library_text("{key: esc_lag.tau_s, absent: 0, range: [0]}"));
  EXPECT_CONTAINS(e, "range");
}

TEST_F(GapLibraryBad, AbsentOutsideTheRange) {
  std::string e = error(library_text("{key: esc_lag.tau_s, absent: 0.05, range: [0, 0.04]}"));
  EXPECT_CONTAINS(e, "esc_lag.tau_s");
  EXPECT_CONTAINS(e, "absent");
  e = error(library_text("{key: esc_lag.tau_s, absent: [0, 0], range: [0, 0.04]}"));  // 2 values for 1
  EXPECT_CONTAINS(e, "esc_lag.tau_s");
  e = error(library_text("{key: esc_lag.tau_s, range: [0, 0.04]}"));
  EXPECT_CONTAINS(e, "absent");
}

TEST_F(GapLibraryBad, ComponentsOutsideTheVectorOrRepeated) {
  const std::string com = "{key: com_offset.offset_B_m, absent: [0, 0, 0], range: [-0.02, 0.02], components: ";
  EXPECT_EQ(error(library_text(com + "[0, 2]}")), "");
  std::string e = error(library_text(com + "[3]}"));
  EXPECT_CONTAINS(e, "component 3");
  EXPECT_CONTAINS(e, "0..2");
  EXPECT_CONTAINS(error(library_text(com + "[1, 1]}")), "repeated");
  EXPECT_CONTAINS(error(library_text(com + "[]}")), "list of component indices");
}

TEST_F(GapLibraryBad, DuplicateName) {
  std::string text = library_text();
  text += text.substr(text.find("  - name"));
  const std::string e = error(text);
  EXPECT_CONTAINS(e, "esc_lag");
  EXPECT_CONTAINS(e, "twice");
}

TEST_F(GapLibraryBad, MissingExperimentAndNothingToFit) {
  std::string text = library_text();
  text.replace(text.find("gap/ident_hover_sea.yaml"), 24, "gap/no_such_experiment.yaml");
  EXPECT_CONTAINS(error(text), "no_such_experiment.yaml");
  EXPECT_CONTAINS(error(library_text("{key: esc_lag.tau_s, absent: 0, range: [0, 0.06], fit: false}")), "no parameter to fit");
}

}  // namespace
}  // namespace hongsim::gap
