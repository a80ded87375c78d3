#pragma once
// The text drawn over each video frame (mjr_overlay, two columns: labels | values). The
// caller fills what it knows; empty or unset fields are left out.
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hongsim::render {

struct OverlayInfo {
  std::string experiment;                               // e.g. "takeoff-att"
  std::string actuation;                                // e.g. "SEA", "CEA"
  std::optional<double> time_s;                         // simulation time
  std::optional<std::array<double, 3>> attitude_error_rad;  // roll, pitch, yaw (paper convention)
  std::optional<std::array<double, 3>> position_error_m;    // world x, y, z
  std::vector<double> rotor_speed_rev_s;                // per rotor; shown with rev/frame
  double fps = 0;                                       // for rev/frame (0: not shown)
  std::vector<std::pair<std::string, std::string>> extra;  // further label/value lines
};

// The two columns for mjr_overlay, lines separated by '\n'. Only ASCII (MuJoCo's fonts).
struct OverlayColumns {
  std::string labels, values;
};
OverlayColumns format_overlay(const OverlayInfo& info);

}  // namespace hongsim::render
