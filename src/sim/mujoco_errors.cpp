#include "sim/mujoco_errors.h"

#include <cstdio>
#include <cstdlib>
#include <mutex>

namespace hongsim {
namespace {

thread_local std::string g_pending_warning;

void on_error(const char* msg) {
  std::fprintf(stderr, "hongsim: MuJoCo error: %s\n", msg);
  std::exit(2);
}

const char* warning_name(int i) {
  switch (i) {
    case mjWARN_INERTIA: return "inertia";
    case mjWARN_CONTACTFULL: return "contact buffer full";
    case mjWARN_CNSTRFULL: return "constraint buffer full";
    case mjWARN_VGEOMFULL: return "visual geom buffer full";
    case mjWARN_BADQPOS: return "bad qpos";
    case mjWARN_BADQVEL: return "bad qvel";
    case mjWARN_BADQACC: return "bad qacc (simulation unstable, MuJoCo reset the data)";
    case mjWARN_BADCTRL: return "bad ctrl";
    default: return "warning";
  }
}

}  // namespace

void record_mujoco_warning(const char* msg) {
  if (g_pending_warning.empty()) g_pending_warning = msg;
}

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = record_mujoco_warning;
    mju_user_error = on_error;
  });
}

void check_mujoco_warnings(const mjData* d, const std::string& context) {
  check_mujoco_warnings(d, context, d ? d->time : 0.0);
}

void check_mujoco_warnings(const mjData* d, const std::string& context, double time_s) {
  std::string message = g_pending_warning;
  if (d) {
    for (int i = 0; i < mjNWARNING; ++i) {
      if (d->warning[i].number > 0 && i != mjWARN_VGEOMFULL) {
        if (message.empty()) message = warning_name(i);
        break;
      }
    }
  }
  if (!message.empty()) {
    g_pending_warning.clear();
    char t[32];
    std::snprintf(t, sizeof t, "%.4f", time_s);
    throw MujocoWarning(context + ": MuJoCo warning at t=" + t + " s: " + message);
  }
}

void clear_mujoco_warnings(mjData* d) {
  g_pending_warning.clear();
  if (d)
    for (int i = 0; i < mjNWARNING; ++i) d->warning[i].number = 0;
}

}  // namespace hongsim
