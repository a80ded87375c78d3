#include "render/overlay.h"

#include <cmath>
#include <cstdio>

namespace hongsim::render {
namespace {

std::string printf_string(const char* format, double a, double b = 0, double c = 0, double e = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b, c, e);
  return buf;
}

void add(OverlayColumns& out, const std::string& label, const std::string& value) {
  if (!out.labels.empty()) {
    out.labels += '\n';
    out.values += '\n';
  }
  out.labels += label;
  out.values += value;
}

}  // namespace

OverlayColumns format_overlay(const OverlayInfo& info) {
  OverlayColumns out;
  if (!info.experiment.empty()) add(out, "experiment", info.experiment);
  if (!info.actuation.empty()) add(out, "actuation", info.actuation);
  if (info.time_s) add(out, "time", printf_string("%.3f s", *info.time_s));
  if (info.attitude_error_rad) {
    const auto& e = *info.attitude_error_rad;
    const double k = 180.0 / M_PI;
    add(out, "att. error", printf_string("roll %+.1f  pitch %+.1f  yaw %+.1f deg", k * e[0], k * e[1], k * e[2]));
  }
  if (info.position_error_m) {
    const auto& e = *info.position_error_m;
    add(out, "pos. error", printf_string("%.3f m  (x %+.3f  y %+.3f  z %+.3f)",
                                         std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]), e[0], e[1], e[2]));
  }
  if (!info.rotor_speed_rev_s.empty()) {
    std::string v;
    for (std::size_t i = 0; i < info.rotor_speed_rev_s.size(); ++i) {
      if (i) v += "  ";
      v += printf_string("%.1f", info.rotor_speed_rev_s[i]);
    }
    v += " rev/s";
    if (info.fps > 0) {
      double mean = 0;
      for (double s : info.rotor_speed_rev_s) mean += std::fabs(s);
      mean /= static_cast<double>(info.rotor_speed_rev_s.size());
      v += printf_string("  (%.2f rev/frame; blades at true phase)", mean / info.fps);
    }
    add(out, "rotors", v);
  }
  for (const auto& [label, value] : info.extra) add(out, label, value);
  return out;
}

}  // namespace hongsim::render
