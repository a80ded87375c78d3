#pragma once
// Render throughput for `hongsim bench`: frames/s of the off-screen renderer (scene update,
// mjr_render, overlay, mjr_readPixels, row flip; no encoding) on Hong He hovering at 1 m with
// the rotors turning, seen from the lab camera.
#include <string>
#include <vector>

#include "render/offscreen_renderer.h"

namespace hongsim::render {

struct RenderBenchResult {
  int width = 0, height = 0;
  int frames = 0;
  double seconds = 0;
  double fps = 0;
  // Process CPU time per frame (all threads: llvmpipe rasterises on every core). On a busy
  // machine fps drops but this stays roughly constant: fps without contention is about
  // 1000 * cores_used / cpu_ms_per_frame.
  double cpu_ms_per_frame = 0;
  std::string gl_renderer;
};

// One size; the first (warm-up) frame is not counted.
RenderBenchResult bench_render(int width, int height, int frames = 60, const RenderQuality& quality = {},
                               const std::string& camera = "lab");

// 640x480 and 1280x720 (the two sizes; target >= 25 frames/s at 640x480).
std::vector<RenderBenchResult> bench_render_standard(int frames = 60);

}  // namespace hongsim::render
