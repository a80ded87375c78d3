// Test entry point: any MuJoCo warning fails the running test (DESIGN §8), unless the
// test provokes it on purpose and says so in its name ("...ExpectsMujocoWarning").
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>

#include "sim/mujoco_errors.h"

namespace {

void fail_on_warning(const char* message) {
  hongsim::record_mujoco_warning(message);
  const testing::TestInfo* info = testing::UnitTest::GetInstance()->current_test_info();
  if (info && std::string(info->name()).find("ExpectsMujocoWarning") == std::string::npos)
    ADD_FAILURE() << "MuJoCo warning: " << message;
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  hongsim::install_mujoco_handlers();
  mju_user_warning = fail_on_warning;
  return RUN_ALL_TESTS();
}
