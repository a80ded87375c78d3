#include "cli/commands.h"
#include "render/scenario_video.h"

namespace hongsim::cli {

void add_video_options(CLI::App& cmd, render::ScenarioVideoOptions& v) {
  cmd.add_option("--video", v.video, "record an H.264 MP4 (off-screen, OSMesa); for paper: a directory");
  cmd.add_option("--strobe", v.strobe, "one PNG with the aircraft at several instants along its path");
  cmd.add_option("--camera", v.camera, "lab | side | chase")->check(CLI::IsMember({"lab", "side", "chase"}))
      ->capture_default_str();
  cmd.add_option("--width", v.width, "video width")->check(CLI::Range(64, 3840))->capture_default_str();
  cmd.add_option("--height", v.height, "video height")->check(CLI::Range(64, 2160))->capture_default_str();
  cmd.add_option("--fps", v.fps, "frames per second")->check(CLI::Range(1.0, 240.0))->capture_default_str();
}

}  // namespace hongsim::cli
