// Bad input gives a clear one-line error naming the file and the problem: malformed MJCF,
// unknown, out-of-range, wrongly sized and missing <custom> parameters, models that lack an
// effect's parameters, and set_param's validation.
#include <gtest/gtest.h>

#include <string>

#include "sim/model.h"
#include "sim/mujoco_errors.h"
#include "sim/params.h"
#include "sim/simulation.h"
#include "support/temp_mjcf.h"
#include "support/error_of.h"

namespace hongsim {
namespace {

using hongsim::testing_support::error_of;

using test::TempMjcfDir;

// A minimal model carrying only the given <custom> numerics.
std::string custom_model(const std::string& numerics) {
  return "<mujoco model=\"params_test\">\n  <custom>\n" + numerics +
         "\n  </custom>\n  <worldbody/>\n</mujoco>\n";
}

void expect_one_line(const std::string& message) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << "multi-line error: " << message;
}

// Evaluates `haystack` once (it may run a simulation or a loader).
#define EXPECT_CONTAINS(haystack, needle)                                              \
  do {                                                                                 \
    const std::string haystack_ = (haystack);                                          \
    EXPECT_NE(haystack_.find(needle), std::string::npos) << "message: " << haystack_; \
  } while (0)

TEST(Params, BundledModelsAreValid) {
  for (const char* f : {"test_stand.xml", "hong_he.xml"})
    EXPECT_NO_THROW(validate_params(load_model(bundled_model(f)).get())) << f;
}

TEST(Params, MissingFileIsNamed) {
  const std::string e = error_of([] { load_model("/nonexistent/dir/model.xml"); });
  EXPECT_CONTAINS(e, "/nonexistent/dir/model.xml");
  EXPECT_CONTAINS(e, "no such MJCF file");
  expect_one_line(e);
}

TEST(Params, MalformedXmlNamesTheFile) {
  TempMjcfDir dir("malformed");
  // Unclosed element.
  const auto file = dir.write("broken.xml", "<mujoco>\n  <worldbody>\n    <body name=\"a\">\n</mujoco>\n");
  const std::string e = error_of([&] { load_model(file); });
  EXPECT_CONTAINS(e, file.string());
  EXPECT_CONTAINS(e, "MJCF error");
  expect_one_line(e);
  // A schema error in a real model (an attribute MuJoCo does not know) inside the shared
  // rotor file: the message names the top-level file.
  const auto stand = dir.replace("rotor.xml", "<joint type=\"hinge\" armature=\"3.7e-5\"",
                                 "<joint type=\"hinge\" armature=\"3.7e-5\" stiffnes=\"1\"");
  const std::string e2 = error_of([&] { load_model(dir.path("test_stand.xml")); });
  EXPECT_CONTAINS(e2, dir.path("test_stand.xml").string());
  EXPECT_CONTAINS(e2, "stiffnes");
  expect_one_line(e2);
  (void)stand;
}

TEST(Params, UnknownParameterIsNamed) {
  TempMjcfDir dir("unknown");
  const auto file = dir.write("m.xml", custom_model("<numeric name=\"air.humidity\" data=\"0.5\"/>"));
  const std::string e = error_of([&] { load_model(file); });
  EXPECT_CONTAINS(e, file.string());
  EXPECT_CONTAINS(e, "unknown <custom> parameter 'air.humidity'");
  expect_one_line(e);
  // A typo in a real model: the bundled rotor with one name misspelt.
  dir.replace("rotor.xml", "name=\"blade_element.cd90\"", "name=\"blade_element.cd_90\"");
  const std::string e2 = error_of([&] { load_model(dir.path("test_stand.xml")); });
  EXPECT_CONTAINS(e2, "test_stand.xml");
  EXPECT_CONTAINS(e2, "'blade_element.cd_90'");
}

TEST(Params, OutOfRangeNamesParameterAndRange) {
  TempMjcfDir dir("range");
  const auto file = dir.write("m.xml", custom_model("<numeric name=\"air.density\" data=\"2.0\"/>"));
  const std::string e = error_of([&] { load_model(file); });
  EXPECT_CONTAINS(e, file.string());
  EXPECT_CONTAINS(e, "'air.density' = 2 is out of range [0.5, 1.5]");
  EXPECT_CONTAINS(e, "kg/m^3");  // the unit, from the catalogue
  expect_one_line(e);
  // In the bundled rotor: a lift slope of 9 per radian is not a thin section.
  dir.replace("rotor.xml", "name=\"blade_element.cl_alpha\" data=\"5.3\"", "name=\"blade_element.cl_alpha\" data=\"9\"");
  const std::string e2 = error_of([&] { load_model(dir.path("test_stand.xml")); });
  EXPECT_CONTAINS(e2, "test_stand.xml");
  EXPECT_CONTAINS(e2, "'blade_element.cl_alpha' = 9 is out of range [2, 7]");
}

TEST(Params, NanValueIsRejectedExpectsMujocoWarning) {
  // MuJoCo's parser itself warns "XML contains a 'NaN'"; hongsim then rejects the value.
  TempMjcfDir dir("nan");
  const auto nan_file = dir.write("nan.xml", custom_model("<numeric name=\"air.density\" data=\"nan\"/>"));
  const std::string e = error_of([&] { load_model(nan_file); });
  EXPECT_CONTAINS(e, nan_file.string());
  EXPECT_CONTAINS(e, "'air.density' = nan is out of range [0.5, 1.5]");
  clear_mujoco_warnings(nullptr);  // the parser's warning must not leak into later tests
}

TEST(Params, FractionalSwitchIsRejected) {
  TempMjcfDir dir("fraction");
  // Switches and counts must be whole numbers.
  const auto frac = dir.write("frac.xml", custom_model(
      "<numeric name=\"rotor_ground_effect.enabled\" data=\"0.5\"/>"
      "<numeric name=\"rotor_ground_effect.min_height_ratio\" data=\"0.5\"/>"));
  const std::string e = error_of([&] { load_model(frac); });
  EXPECT_CONTAINS(e, "'rotor_ground_effect.enabled' = 0.5 is out of range [0, 1] (whole numbers)");
}

TEST(Params, WrongSizeIsNamed) {
  TempMjcfDir dir("size");
  const auto file = dir.write("m.xml", custom_model("<numeric name=\"air.density\" data=\"1.2 1.3\"/>"));
  const std::string e = error_of([&] { load_model(file); });
  EXPECT_CONTAINS(e, "parameter 'air.density' has 2 values, expected 1");
  expect_one_line(e);
  // Paired tables must match in length.
  dir.replace("powertrain.xml", "data=\"0 0.05 0.1 0.2", "data=\"0.05 0.1 0.2");
  EXPECT_CONTAINS(error_of([&] { load_model(dir.path("test_stand.xml")); }),
                  "battery.ocv_soc and battery.ocv_cell_v differ in length");
}

TEST(Params, MissingParameterOfAPresentEffect) {
  TempMjcfDir dir("missing");
  const auto file = dir.write("m.xml", custom_model("<numeric name=\"rotor_ground_effect.enabled\" data=\"1\"/>"));
  const std::string e = error_of([&] { load_model(file); });
  EXPECT_CONTAINS(e, file.string());
  EXPECT_CONTAINS(e, "missing <custom> parameter 'rotor_ground_effect.min_height_ratio'");
  expect_one_line(e);
  // Deleting one line of the shared rotor: no silent default (DESIGN 8, "RotorS habits").
  dir.replace("rotor.xml", "<numeric name=\"blade_element.cd2\" data=\"1.6\"/>", "");
  EXPECT_CONTAINS(error_of([&] { load_model(dir.path("test_stand.xml")); }),
                  "missing <custom> parameter 'blade_element.cd2'");
}

TEST(Params, ModelWithoutAnEffectsParametersFailsAtSimulation) {
  // The stand without powertrain.xml: the battery group is absent altogether, which loading
  // accepts (a model need not have a battery) but the powertrain effect cannot run without.
  TempMjcfDir dir("no_battery");
  dir.replace("test_stand.xml", "<include file=\"powertrain.xml\"/>", "");
  ModelPtr m = load_model(dir.path("test_stand.xml"));
  const std::string e = error_of([&] { Simulation sim(std::move(m)); });
  EXPECT_CONTAINS(e, "model has no <custom> parameter 'battery.");
  expect_one_line(e);
}

TEST(Params, SetParamValidates) {
  ModelPtr m = load_model(bundled_model("test_stand.xml"));
  EXPECT_CONTAINS(error_of([&] { set_param(m.get(), "blade_element.chord", {0.02}); }),
                  "unknown parameter 'blade_element.chord'");
  // Known to hongsim but not in this model (the stand has no servos).
  EXPECT_CONTAINS(error_of([&] { set_param(m.get(), "servo.update_hz", {50}); }),
                  "parameter 'servo.update_hz' is not part of this model");
  EXPECT_CONTAINS(error_of([&] { set_param(m.get(), "air.density", {1.2, 1.3}); }),
                  "parameter 'air.density' needs 1 values, got 2");
  EXPECT_CONTAINS(error_of([&] { set_param(m.get(), "blade_element.n_elements", {3}); }),
                  "'blade_element.n_elements' = 3 is out of range [4, 40]");
  EXPECT_CONTAINS(error_of([&] { set_param(m.get(), "blade_element.n_elements", {12.5}); }),
                  "(whole numbers)");
  // A rejected value leaves the model untouched; an accepted one is read back.
  EXPECT_EQ(param(m.get(), "blade_element.n_elements"), 10);
  set_param(m.get(), "blade_element.n_elements", {12});
  EXPECT_EQ(param(m.get(), "blade_element.n_elements"), 12);
  EXPECT_NO_THROW(validate_params(m.get()));
  // Tables keep their length.
  const auto soc = param_vector(m.get(), "battery.ocv_soc");
  EXPECT_CONTAINS(error_of([&] { set_param(m.get(), "battery.ocv_soc", {0, 1}); }),
                  "needs " + std::to_string(soc.size()) + " values, got 2");
  // Reading a parameter the model does not have names it.
  EXPECT_CONTAINS(error_of([&] { param(m.get(), "servo.update_hz"); }),
                  "model has no <custom> parameter 'servo.update_hz'");
}

TEST(Params, EveryCatalogueEntryIsSane) {
  for (const ParamSpec& s : param_catalog()) {
    EXPECT_NE(s.name.find('.'), std::string::npos) << s.name;
    EXPECT_LE(s.min, s.max) << s.name;
    EXPECT_GE(s.size, 0) << s.name;
    EXPECT_FALSE(s.doc.empty()) << s.name;
    EXPECT_EQ(find_param_spec(s.name), &s) << "duplicate " << s.name;
  }
  // Every parameter of the bundled aircraft is in the catalogue (else loading would fail)
  // and every effect of the catalogue that the aircraft uses is complete.
  ModelPtr m = load_model(bundled_model("hong_he.xml"));
  for (const char* effect : {"blade_element", "induced_inflow", "rotor_ground_effect", "motor_esc",
                             "battery", "encoder", "servo", "imu", "air"})
    EXPECT_TRUE(has_effect_params(m.get(), effect)) << effect;
}

}  // namespace
}  // namespace hongsim
