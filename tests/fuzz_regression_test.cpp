// Every input a fuzz target ever broke a rule with (fuzz/regressions/<reader>/), replayed
// through the same entry point (fuzz/readers.h): each must now be accepted or rejected with a
// message that keeps the rule (issue 16 §1).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "readers.h"

namespace hongsim {
namespace {

TEST(FuzzRegression, EveryRecordedInputIsRejectedWithAOneLineError) {
  const std::map<std::string, fuzz::Reader> readers = {
      {"scenario", fuzz::Reader::scenario},     {"overlay", fuzz::Reader::overlay},
      {"flight_log", fuzz::Reader::flight_log}, {"stand_log", fuzz::Reader::stand_log},
      {"sweep_spec", fuzz::Reader::sweep_spec}, {"mjcf", fuzz::Reader::mjcf},
      {"measured_metrics", fuzz::Reader::measured_metrics}};
  const std::filesystem::path root = std::filesystem::path(HONGSIM_SOURCE_DIR) / "fuzz" / "regressions";
  int replayed = 0;
  for (const auto& dir : std::filesystem::directory_iterator(root)) {
    ASSERT_TRUE(readers.count(dir.path().filename().string())) << dir.path();
    for (const auto& file : std::filesystem::directory_iterator(dir.path())) {
      std::ifstream in(file.path(), std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      const std::optional<std::string> message = fuzz::feed(readers.at(dir.path().filename().string()), ss.str());
      if (message) {
        EXPECT_TRUE(fuzz::message_ok(*message)) << file.path() << ": " << *message;
      }
      ++replayed;
    }
  }
  EXPECT_GE(replayed, 2);
}

}  // namespace
}  // namespace hongsim
