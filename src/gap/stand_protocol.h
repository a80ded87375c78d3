#pragma once
// A test-stand protocol is data (YAML, issue 12 §2 `--stand`): which stand model and overlays,
// the cyclic law's lag compensation, and a list of segments of constant throttle C, cyclic
// amplitude A, phase phi and axial inflow, flown back to back on the stand from a warm start.
// Loaded with the scenarios' strictness: an unknown key, a wrong type or an out-of-range
// value is one line naming the file, the line and the key.
//
//   name: ident_stand
//   spin_up: 0.6                # s at the first segment's throttle before t = 0, not logged
//   segments:
//     - {duration: 1.0, throttle: 0.56}
//     - {duration: 0.5, throttle: 0.56, amplitude: 0.08, phase_deg: 90}
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/model_overlay.h"

namespace hongsim::gap {

struct StandSegment {
  double duration_s;
  double throttle, amplitude, phase_deg;  // C, A (throttle units), phi (commanded moment direction)
  double v_axial_m_s = 0;                 // axial inflow from the thrust side (a wind tunnel)
};

struct StandProtocol {
  std::filesystem::path file;
  std::string name;
  std::filesystem::path model;                  // resolved; default the bundled test_stand.xml
  std::vector<std::filesystem::path> overlays;  // resolved, applied in order
  EffectOverlay effects;                        // inline overlay, over the files
  std::vector<StandSegment> segments;           // flown back to back from a warm start at the first
  double spin_up_s = 0.6;                       // before t = 0, at the first segment's throttle, not logged
  double load_cell_rate_hz = 1000;              // the log's rate
  double gamma0_deg = 0;                        // lag compensation of the stand's law (default: the mixer's)
  bool use_encoder = true;                      // false: the law sees the true rotor angle
  std::uint64_t seed = 1;

  double duration_s() const;  // sum of the segments
  // The segment flown at time t (t from 0; the last one beyond the end).
  const StandSegment& segment_at(double t_s) const;
};

// `overrides` are --set KEY=VALUE strings as for scenarios (e.g. spin_up=0.3,
// segments=[{duration: 1, throttle: 0.5}]), applied before validation. Relative model and
// overlay paths resolve against the protocol's folder, then the bundled mjcf/ folder.
// gamma0_deg defaults to the model's mixer.gamma0_deg, or, as the stand model carries no mixer,
// to the bundled aircraft's (hong_he.xml): the stand flies the aircraft's law.
StandProtocol load_stand_protocol(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

}  // namespace hongsim::gap
