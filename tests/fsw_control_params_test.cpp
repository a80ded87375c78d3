// Controller parameters by PX4 name: set/get, unknown names with suggestions, ranges.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "fsw/control/attitude_control.h"
#include "fsw/control/control_params.h"
#include "fsw/control/position_control.h"
#include "fsw/control/rate_control.h"

namespace hongsim::control {
namespace {

std::string message_of(ControlParams& p, const std::string& name, double value) {
  try {
    set_param(p, name, value);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(FswControlParams, SetAndGetByPx4Name) {
  ControlParams p = default_params();
  set_param(p, "MC_PITCHRATE_P", 31.5);
  set_param(p, "MPC_XY_P", 1.2);
  set_param(p, "MC_YAW_WEIGHT", 0.7);
  set_param(p, "MPC_YAW_MODE", 3);
  EXPECT_EQ(p.rate.MC_PITCHRATE_P, 31.5);
  EXPECT_EQ(p.position.MPC_XY_P, 1.2);
  EXPECT_EQ(p.attitude.MC_YAW_WEIGHT, 0.7);
  EXPECT_EQ(p.position.MPC_YAW_MODE, 3);
  EXPECT_EQ(get_param(p, "MC_PITCHRATE_P"), 31.5);
  EXPECT_EQ(get_param(p, "MPC_YAW_MODE"), 3.0);
  // Every listed name round-trips through set/get on its own field.
  std::set<std::string> seen;
  for (const ParamInfo& info : control_param_info()) {
    EXPECT_TRUE(seen.insert(info.name).second) << "duplicate " << info.name;
    ControlParams q = default_params();
    const double v = info.integer ? get_param(q, info.name) : std::min(info.max, std::max(info.min, 0.37));
    set_param(q, info.name, v);
    EXPECT_EQ(get_param(q, info.name), v) << info.name;
  }
  EXPECT_EQ(control_param_names().size(), control_param_info().size());
  for (const char* required : {"MPC_XY_P", "MPC_Z_P", "MPC_XY_VEL_P_ACC", "MPC_XY_VEL_I_ACC", "MPC_XY_VEL_D_ACC",
                               "MPC_Z_VEL_P_ACC", "MPC_Z_VEL_I_ACC", "MPC_Z_VEL_D_ACC", "MPC_XY_VEL_MAX",
                               "MPC_Z_VEL_MAX_UP", "MPC_Z_VEL_MAX_DN", "MPC_TILTMAX_AIR", "MPC_THR_HOVER",
                               "MPC_THR_MIN", "MPC_THR_MAX", "MPC_ACC_HOR_MAX", "MC_ROLL_P", "MC_PITCH_P", "MC_YAW_P",
                               "MC_YAW_WEIGHT", "MC_ROLLRATE_MAX", "MC_PITCHRATE_MAX", "MC_YAWRATE_MAX",
                               "MC_ROLLRATE_P", "MC_ROLLRATE_I", "MC_ROLLRATE_D", "MC_ROLLRATE_FF", "MC_RR_INT_LIM",
                               "MC_PITCHRATE_I", "MC_PR_INT_LIM", "MC_YAWRATE_P", "MC_YR_INT_LIM", "MC_DTERM_CUTOFF"})
    EXPECT_TRUE(seen.count(required)) << required;
}

TEST(FswControlParams, UnknownNameThrowsWithSuggestions) {
  ControlParams p = default_params();
  const std::string m = message_of(p, "MC_ROLRATE_P", 1.0);
  EXPECT_NE(m.find("unknown controller parameter \"MC_ROLRATE_P\""), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean MC_ROLLRATE_P"), std::string::npos) << m;
  // Lower case and partial names are suggested too, but not accepted.
  EXPECT_NE(message_of(p, "mc_pitchrate_p", 1.0).find("MC_PITCHRATE_P"), std::string::npos);
  EXPECT_NE(message_of(p, "TILTMAX", 1.0).find("MPC_TILTMAX_AIR"), std::string::npos);
  EXPECT_NE(message_of(p, "MPC_XY_VEL_P", 1.0).find("MPC_XY_VEL_P_ACC"), std::string::npos);
  EXPECT_THROW(get_param(p, "NOPE"), std::invalid_argument);
  EXPECT_EQ(closest_param_names("MC_YR_INT_LIM").front(), "MC_YR_INT_LIM");
  EXPECT_TRUE(closest_param_names("COMPLETELY_UNRELATED_THING").empty());
}

TEST(FswControlParams, RejectsOutOfRangeAndNonInteger) {
  ControlParams p = default_params();
  EXPECT_NE(message_of(p, "MC_YAW_WEIGHT", 1.5).find("outside"), std::string::npos);
  EXPECT_NE(message_of(p, "MC_ROLLRATE_P", -1.0).find("outside"), std::string::npos);
  EXPECT_NE(message_of(p, "MPC_TILTMAX_AIR", NAN).find("not finite"), std::string::npos);
  EXPECT_NE(message_of(p, "HS_DTERM_ORDER", 1.5).find("integer"), std::string::npos);
  EXPECT_NE(message_of(p, "MPC_YAW_MODE", 2).find("supported"), std::string::npos);
  EXPECT_EQ(p.attitude.MC_YAW_WEIGHT, default_params().attitude.MC_YAW_WEIGHT);  // unchanged
}

TEST(FswControlParams, DefaultsAreAcceptedByTheControllers) {
  const ControlParams p = default_params();
  EXPECT_NO_THROW(PositionControl(p.position, 2.25));
  EXPECT_NO_THROW(AttitudeControl(p.attitude));
  EXPECT_NO_THROW(RateControl(p.rate, 1000.0, Eigen::Vector3d(0.1255, 0.0505, 0.0790).asDiagonal()));
  // Hover thrust = 1 / (thrust-to-weight 2.5) of the paper's Table I.
  EXPECT_DOUBLE_EQ(p.position.MPC_THR_HOVER, 1.0 / 2.5);
}

}  // namespace
}  // namespace hongsim::control
