#include "fsw/control/control_params.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hongsim::control {

RateAxisParams RateControlParams::axis(int i) const {
  switch (i) {
    case 0: return {MC_ROLLRATE_P, MC_ROLLRATE_I, MC_ROLLRATE_D, MC_ROLLRATE_FF, MC_ROLLRATE_K, MC_RR_INT_LIM};
    case 1: return {MC_PITCHRATE_P, MC_PITCHRATE_I, MC_PITCHRATE_D, MC_PITCHRATE_FF, MC_PITCHRATE_K, MC_PR_INT_LIM};
    case 2: return {MC_YAWRATE_P, MC_YAWRATE_I, MC_YAWRATE_D, MC_YAWRATE_FF, MC_YAWRATE_K, MC_YR_INT_LIM};
    default: throw std::invalid_argument("RateControlParams::axis: axis " + std::to_string(i) + " not in 0..2");
  }
}

ControlParams default_params() { return ControlParams{}; }

namespace {

struct ParamEntry {
  ParamInfo info;
  double (*get)(const ControlParams&);
  void (*set)(ControlParams&, double);
};

constexpr double kInf = 1e300;

#define HS_PARAM(group, NAME, unit, lo, hi)                                                   \
  ParamEntry {                                                                              \
    ParamInfo{#NAME, unit, lo, hi, false},                                                  \
        [](const ControlParams& p) -> double { return p.group.NAME; },                      \
        [](ControlParams& p, double v) { p.group.NAME = v; }                                \
  }
#define HS_PARAM_INT(group, NAME, lo, hi)                                                     \
  ParamEntry {                                                                              \
    ParamInfo{#NAME, "-", lo, hi, true},                                                    \
        [](const ControlParams& p) -> double { return static_cast<double>(p.group.NAME); }, \
        [](ControlParams& p, double v) { p.group.NAME = static_cast<int>(std::lround(v)); } \
  }

const std::vector<ParamEntry>& entries() {
  static const std::vector<ParamEntry> table = {
      HS_PARAM(position, MPC_XY_P, "1/s", 0, kInf),
      HS_PARAM(position, MPC_Z_P, "1/s", 0, kInf),
      HS_PARAM(position, MPC_XY_VEL_P_ACC, "1/s", 0, kInf),
      HS_PARAM(position, MPC_XY_VEL_I_ACC, "1/s^2", 0, kInf),
      HS_PARAM(position, MPC_XY_VEL_D_ACC, "-", 0, kInf),
      HS_PARAM(position, MPC_Z_VEL_P_ACC, "1/s", 0, kInf),
      HS_PARAM(position, MPC_Z_VEL_I_ACC, "1/s^2", 0, kInf),
      HS_PARAM(position, MPC_Z_VEL_D_ACC, "-", 0, kInf),
      HS_PARAM_INT(position, HS_VEL_D_FF, 0, 1),
      HS_PARAM(position, MPC_XY_VEL_MAX, "m/s", 0, kInf),
      HS_PARAM(position, MPC_Z_VEL_MAX_UP, "m/s", 0, kInf),
      HS_PARAM(position, MPC_Z_VEL_MAX_DN, "m/s", 0, kInf),
      HS_PARAM(position, MPC_TILTMAX_AIR, "deg", 0, 89),
      HS_PARAM(position, MPC_THR_HOVER, "-", 0.01, 1),
      HS_PARAM(position, MPC_THR_MIN, "-", 0, 1),
      HS_PARAM(position, MPC_THR_MAX, "-", 0, 1),
      HS_PARAM(position, MPC_THR_XY_MARG, "-", 0, 1),
      HS_PARAM(position, MPC_ACC_HOR_MAX, "m/s^2", -kInf, kInf),
      HS_PARAM_INT(position, MPC_YAW_MODE, 0, 3),
      HS_PARAM(position, HS_YAW_VEL_MIN, "m/s", 0, kInf),
      HS_PARAM_INT(position, HS_YAW_VEL_SRC, 0, 1),
      HS_PARAM(attitude, MC_ROLL_P, "1/s", 0, kInf),
      HS_PARAM(attitude, MC_PITCH_P, "1/s", 0, kInf),
      HS_PARAM(attitude, MC_YAW_P, "1/s", 0, kInf),
      HS_PARAM(attitude, MC_YAW_WEIGHT, "-", 0, 1),
      HS_PARAM(attitude, MC_ROLLRATE_MAX, "deg/s", 0, kInf),
      HS_PARAM(attitude, MC_PITCHRATE_MAX, "deg/s", 0, kInf),
      HS_PARAM(attitude, MC_YAWRATE_MAX, "deg/s", 0, kInf),
      HS_PARAM(rate, MC_ROLLRATE_P, "1/s", 0, kInf),
      HS_PARAM(rate, MC_ROLLRATE_I, "1/s^2", 0, kInf),
      HS_PARAM(rate, MC_ROLLRATE_D, "-", 0, kInf),
      HS_PARAM(rate, MC_ROLLRATE_FF, "1/s", 0, kInf),
      HS_PARAM(rate, MC_ROLLRATE_K, "-", 0, kInf),
      HS_PARAM(rate, MC_RR_INT_LIM, "rad/s^2", 0, kInf),
      HS_PARAM(rate, MC_PITCHRATE_P, "1/s", 0, kInf),
      HS_PARAM(rate, MC_PITCHRATE_I, "1/s^2", 0, kInf),
      HS_PARAM(rate, MC_PITCHRATE_D, "-", 0, kInf),
      HS_PARAM(rate, MC_PITCHRATE_FF, "1/s", 0, kInf),
      HS_PARAM(rate, MC_PITCHRATE_K, "-", 0, kInf),
      HS_PARAM(rate, MC_PR_INT_LIM, "rad/s^2", 0, kInf),
      HS_PARAM(rate, MC_YAWRATE_P, "1/s", 0, kInf),
      HS_PARAM(rate, MC_YAWRATE_I, "1/s^2", 0, kInf),
      HS_PARAM(rate, MC_YAWRATE_D, "-", 0, kInf),
      HS_PARAM(rate, MC_YAWRATE_FF, "1/s", 0, kInf),
      HS_PARAM(rate, MC_YAWRATE_K, "-", 0, kInf),
      HS_PARAM(rate, MC_YR_INT_LIM, "rad/s^2", 0, kInf),
      HS_PARAM(rate, MC_DTERM_CUTOFF, "Hz", 0, kInf),
      HS_PARAM_INT(rate, HS_DTERM_ORDER, 1, 2),
  };
  return table;
}

#undef HS_PARAM
#undef HS_PARAM_INT

const ParamEntry* find(const std::string& name) {
  for (const auto& e : entries())
    if (name == e.info.name) return &e;
  return nullptr;
}

std::string upper(const std::string& s) {
  std::string u = s;
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

const ParamEntry& require(const std::string& name) {
  const ParamEntry* e = find(name);
  if (e) return *e;
  std::ostringstream msg;
  msg << "unknown controller parameter \"" << name << "\"";
  const auto close = closest_param_names(name);
  if (!close.empty()) {
    msg << "; did you mean ";
    for (std::size_t i = 0; i < close.size(); ++i) msg << (i ? ", " : "") << close[i];
    msg << "?";
  }
  msg << " (" << entries().size() << " known parameters, see control_param_names())";
  throw std::invalid_argument(msg.str());
}

}  // namespace

void set_param(ControlParams& params, const std::string& name, double value) {
  const ParamEntry& e = require(name);
  std::ostringstream msg;
  if (!std::isfinite(value)) {
    msg << "controller parameter " << name << ": value " << value << " is not finite";
    throw std::invalid_argument(msg.str());
  }
  if (value < e.info.min || value > e.info.max) {
    msg << "controller parameter " << name << " = " << value << " [" << e.info.unit << "] is outside ["
        << e.info.min << ", " << (e.info.max >= kInf ? std::string("inf") : std::to_string(e.info.max)) << "]";
    throw std::invalid_argument(msg.str());
  }
  if (e.info.integer && value != std::round(value)) {
    msg << "controller parameter " << name << " = " << value << " must be an integer";
    throw std::invalid_argument(msg.str());
  }
  if (name == "MPC_YAW_MODE" && value != 0 && value != 3) {
    msg << "controller parameter MPC_YAW_MODE = " << value
        << ": only 0 (yaw from the setpoint) and 3 (along trajectory) are supported";
    throw std::invalid_argument(msg.str());
  }
  e.set(params, value);
}

double get_param(const ControlParams& params, const std::string& name) { return require(name).get(params); }

const std::vector<ParamInfo>& control_param_info() {
  static const std::vector<ParamInfo> info = [] {
    std::vector<ParamInfo> v;
    for (const auto& e : entries()) v.push_back(e.info);
    return v;
  }();
  return info;
}

std::vector<std::string> control_param_names() {
  std::vector<std::string> names;
  for (const auto& e : entries()) names.emplace_back(e.info.name);
  return names;
}

std::vector<std::string> closest_param_names(const std::string& name, std::size_t max_count) {
  const std::string query = upper(name);
  struct Scored {
    std::size_t score;
    std::string name;
  };
  std::vector<Scored> scored;
  for (const auto& e : entries()) {
    const std::string known = e.info.name;
    std::size_t d = edit_distance(query, known);
    // A query that is a piece of a known name ("ROLLRATE_P") is a strong hint.
    if (query.size() >= 3 && known.find(query) != std::string::npos) d = std::min<std::size_t>(d, 1);
    const std::size_t tolerance = std::max<std::size_t>(3, query.size() / 3);
    if (d <= tolerance) scored.push_back({d, known});
  }
  std::stable_sort(scored.begin(), scored.end(), [](const Scored& a, const Scored& b) { return a.score < b.score; });
  std::vector<std::string> out;
  for (std::size_t i = 0; i < scored.size() && i < max_count; ++i) out.push_back(scored[i].name);
  return out;
}

}  // namespace hongsim::control
