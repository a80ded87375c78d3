#pragma once
// `hongsim synth`: measured data with an effect hidden (issue 12 §2). The scenario flies with
// the truth overlay, and its log is written as the real aircraft would have logged it
// (gap/measurement.h). The truth goes to DIR/truth/, which the gap workflow never reads.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "gap/measurement.h"
#include "sim/model_overlay.h"

namespace hongsim::gap {

struct SynthOptions {
  std::filesystem::path scenario;
  std::vector<std::string> sets;       // --set KEY=VALUE on the scenario
  std::vector<std::filesystem::path> truth;  // overlays with the hidden effects (may be empty: a null case)
  EffectOverlay truth_inline;          // further hidden effects (gap-eval)
  std::uint64_t seed = 1;
  std::filesystem::path out_dir;
  MeasurementNoise noise;              // how the aircraft logs it
  bool quiet = false;
};

// Writes DIR/log.csv, DIR/log.json and DIR/truth/{overlay.yaml,truth.json}; returns the log path.
std::filesystem::path synthesize(const SynthOptions& options);

// `hongsim synth --stand`: the same for a test-stand protocol (gap/stand_protocol.h). The
// protocol flies on the stand with the truth merged over its effects and DIR/log.csv is the
// stand's record (gap/stand_log.h, measured with StandNoise{} drawn from the seed).
struct StandSynthOptions {
  std::filesystem::path protocol;
  std::vector<std::string> sets;             // --set KEY=VALUE on the protocol
  std::vector<std::filesystem::path> truth;  // overlays with the hidden effects (may be empty)
  EffectOverlay truth_inline;
  std::uint64_t seed = 1;
  std::filesystem::path out_dir;
};
std::filesystem::path synthesize_stand(const StandSynthOptions& options);

}  // namespace hongsim::gap
