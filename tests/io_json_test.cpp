#include "io/json_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include "support/scratch_dir.h"

namespace fs = std::filesystem;
using hongsim::io::read_json;
using hongsim::io::write_json;

namespace {

using hongsim::testing_support::ScratchDir;
using hongsim::testing_support::slurp;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::string error_of(const fs::path& p) {
  try {
    read_json(p);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(IoJson, DoublesRoundTripBitExact) {
  ScratchDir dir("doubles");
  const double values[] = {0.1 + 0.2,
                           1e-300,
                           -0.0,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           -2.2250738585072014e-308,
                           123456789.123456789,
                           1e22,
                           2.0 / 3.0};
  nlohmann::json j;
  for (const double v : values) j["v"].push_back(v);
  write_json(dir.path / "v.json", j);
  const nlohmann::json back = read_json(dir.path / "v.json");
  ASSERT_EQ(back["v"].size(), std::size(values));
  for (std::size_t i = 0; i < std::size(values); ++i) {
    EXPECT_TRUE(same_bits(back["v"][i].get<double>(), values[i])) << "index " << i;
  }
}

TEST(IoJson, NonFiniteWrittenAsNull) {
  ScratchDir dir("nonfinite");
  const nlohmann::json j = {{"nan", std::nan("")},
                            {"inf", std::numeric_limits<double>::infinity()},
                            {"ninf", -std::numeric_limits<double>::infinity()},
                            {"ok", 1.5}};
  write_json(dir.path / "nf.json", j);
  const nlohmann::json back = read_json(dir.path / "nf.json");
  EXPECT_TRUE(back["nan"].is_null());
  EXPECT_TRUE(back["inf"].is_null());
  EXPECT_TRUE(back["ninf"].is_null());
  EXPECT_EQ(back["ok"].get<double>(), 1.5);
}

TEST(IoJson, PrettyPrintedWithIndentTwo) {
  ScratchDir dir("pretty");
  write_json(dir.path / "p.json", {{"seed", 7}, {"rates", {{"log_hz", 200}}}});
  EXPECT_EQ(slurp(dir.path / "p.json"),
            "{\n  \"rates\": {\n    \"log_hz\": 200\n  },\n  \"seed\": 7\n}\n");
}

TEST(IoJson, ReadErrorsNameTheFile) {
  ScratchDir dir("errors");
  const fs::path missing = dir.path / "missing.json";
  EXPECT_EQ(error_of(missing).rfind(missing.string() + ": cannot open", 0), 0u);
  EXPECT_EQ(error_of(dir.path).rfind(dir.path.string() + ": cannot open", 0), 0u);

  const fs::path broken = dir.path / "broken.json";
  std::ofstream(broken) << "{\"a\": 1,\n  oops}";
  const std::string msg = error_of(broken);
  EXPECT_EQ(msg.rfind(broken.string() + ": invalid JSON", 0), 0u) << msg;
  EXPECT_NE(msg.find("line 2"), std::string::npos) << msg;
}

TEST(IoJson, UnserialisableValueNamesFileAndWritesNothing) {
  ScratchDir dir("utf8");
  const fs::path file = dir.path / "bad.json";
  try {
    write_json(file, {{"name", std::string("\xff\xfe")}});
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": ", 0), 0u) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir.path));
}
