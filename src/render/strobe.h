#pragma once
// A strobe still (like the paper's Fig. 8): the aircraft drawn at N instants along its path
// in one picture, over a faded background, with the path of its centre of mass as a line.
//
// Alongside the simulation (on_step every step, like VideoRecorder) it keeps only what the
// picture needs: qpos, qvel and time of each of the N instants, and a few hundred path
// points. finish() builds one mjvScene with the whole model at the last instant and the
// aircraft's geoms (mjv_addGeoms, dynamic category) and rotor discs at every other instant,
// draws it shaded and once more as a segmentation image (geom index per pixel), keeps the
// aircraft and path pixels and fades everything else towards white, and writes a PNG.
#include <mujoco/mujoco.h>

#include <array>
#include <filesystem>
#include <memory>
#include <vector>

#include "render/image.h"
#include "render/offscreen_renderer.h"

namespace hongsim::render {

struct StrobeOptions {
  std::filesystem::path out;          // .png
  int instants = 8;                   // N >= 1
  double t_start = 0, t_end = 0;      // instants t_j = t_start + j (t_end - t_start) / (N - 1)
  double fade = 0.6;                  // background blended this far towards white (0..1)
  bool path = true;                   // centre-of-mass path as a thin line
  float path_rgba[4] = {0.1f, 0.4f, 0.95f, 1.0f};
  std::string path_body = "airframe"; // body whose origin traces the path
  // Camera: by default "overview", aimed at the middle of the captured poses from the lab
  // camera's side (azimuth 37 deg) and 50 deg above, at the distance that fits them all in
  // the picture. Any camera of RenderOptions can be chosen instead.
  RenderOptions render = default_render();
  static RenderOptions default_render() {
    RenderOptions r;
    r.camera.name = "overview";
    r.camera.azimuth_deg = 37;
    r.camera.elevation_deg = -50;
    return r;
  }
};

class StrobeRecorder {
 public:
  // Checks the output path and the camera and creates the renderer (OSMesa) up front.
  StrobeRecorder(const mjModel* m, StrobeOptions options);
  // The same checks without OpenGL: output path, options, camera name.
  static void preflight(const mjModel* m, const StrobeOptions& options);
  ~StrobeRecorder();

  void on_step(const mjModel* m, const mjData* d);

  // Renders the composite and writes the PNG atomically. Throws if the simulation stopped
  // before the last instant.
  void finish(bool flight_ended_early = false);  // early: compose the instants captured so far

  // The composite of the instants captured so far (needs at least one).
  RgbImage compose();

  // The overview camera's aim: centre of the captured poses and the distance that shows
  // them all (with the aircraft's size as margin).
  void frame_overview(double lookat[3], double* distance) const;

  int instants_captured() const { return static_cast<int>(captured_); }
  double instant_time(int j) const;
  OffscreenRenderer& renderer() { return *renderer_; }

 private:
  const mjModel* m_;
  StrobeOptions options_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::vector<double> qpos_, qvel_, time_;  // instants x nq, instants x nv, instants
  std::size_t captured_ = 0;
  int path_body_ = -1;
  double path_interval_ = 0, next_path_time_ = 0;
  std::vector<std::array<double, 3>> path_;
  double tolerance_;
};

}  // namespace hongsim::render
