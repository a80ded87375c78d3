#pragma once
// Video and strobe still of a scenario run: what `hongsim run/paper --video/--strobe` use.
// Everything is checked (OSMesa, ffmpeg, writable paths) before any simulation time is
// spent; the recorders only read mjData, so a run logs the same with or without them.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "sim/runner.h"
#include "sim/scenario.h"

namespace hongsim::render {

class VideoRecorder;
class StrobeRecorder;

struct ScenarioVideoOptions {
  std::filesystem::path video;   // .mp4; empty: none
  std::filesystem::path strobe;  // .png; empty: none
  std::string camera = "lab";
  int width = 1280, height = 720;
  double fps = 30;
  int strobe_instants = 9;
};

class ScenarioVideo {
 public:
  // Loads the scenario's model only to check the outputs (preflight); throws a one-line error.
  ScenarioVideo(const Scenario& scenario, ScenarioVideoOptions options);
  ~ScenarioVideo();
  RunObserver observer();  // pass as RunOptions::observer
  // Renames the finished files into place; called by the observer on the flight's last step
  // (and harmless afterwards). A run that stopped before (diverged, killed) leaves no video
  // behind; a flight that its scenario ended early (stop_at_speed) keeps the frames it has.
  void finish(bool flight_ended_early = false);

 private:
  void on_step(const Simulation& sim, const FlightSoftware& fsw, double flight_time, bool last_step);
  Scenario scenario_;
  ScenarioVideoOptions options_;
  std::unique_ptr<VideoRecorder> video_;
  std::unique_ptr<StrobeRecorder> strobe_;
  bool finished_ = false;
};

}  // namespace hongsim::render
