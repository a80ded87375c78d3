#pragma once
// Records a video alongside a simulation: call on_step() once before the first physics step
// and after every step; it renders and encodes a frame whenever one is due (frame_scheduler.h)
// and otherwise returns at once. It only reads the simulation's mjData (qpos, qvel, time):
// the physics is bit-identical with and without a recorder.
//
// Construction does every check first (output path writable, ffmpeg present, frame size,
// camera name, OSMesa context) so a bad setup fails with one line before any simulation
// time is spent.
#include <mujoco/mujoco.h>

#include <filesystem>
#include <memory>

#include "render/frame_scheduler.h"
#include "render/offscreen_renderer.h"
#include "render/overlay.h"
#include "render/video_writer.h"

namespace hongsim::render {

struct VideoOptions {
  std::filesystem::path out;     // .mp4
  double duration = 0;           // simulated seconds to record, from t0
  double t0 = 0;                 // simulation time of frame 0
  double fps = 30;
  RenderOptions render;          // size, camera, quality, rotor style
  int crf = 23;
  std::string preset = "veryfast";
};

class VideoRecorder {
 public:
  // The checks that need no OpenGL and start nothing (output path, ffmpeg, frame format,
  // duration, camera name), for a runner to call on every output before building anything.
  static void preflight(const mjModel* m, const VideoOptions& options);

  VideoRecorder(const mjModel* m, VideoOptions options);
  ~VideoRecorder();  // without finish(): no video is left at options.out

  // Text the caller keeps up to date (experiment, actuation, errors, extra lines); time and
  // rotor speeds are filled in by the recorder at each frame.
  OverlayInfo& overlay() { return overlay_; }

  // True if on_step() at time t will render a frame (e.g. to update the overlay only then).
  bool frame_due(double t) const { return schedule_.due(t) > 0; }

  // Renders and encodes the frames due at d->time. m must be the model given at construction.
  void on_step(const mjModel* m, const mjData* d);

  // Finalises the MP4. Throws if the simulation stopped before the last scheduled frame
  // (the file is then not written) or if encoding failed; `flight_ended_early`: the flight
  // was meant to end there, the frames so far make the video.
  void finish(bool flight_ended_early = false);

  const FrameScheduler& schedule() const { return schedule_; }
  long frames_written() const { return writer_ ? writer_->frames_written() : 0; }
  double render_seconds() const { return render_seconds_; }  // wall time spent rendering
  OffscreenRenderer& renderer() { return *renderer_; }
  const VideoOptions& options() const { return options_; }

 private:
  const mjModel* m_;
  VideoOptions options_;
  FrameScheduler schedule_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::unique_ptr<VideoWriter> writer_;
  OverlayInfo overlay_, frame_info_;
  double render_seconds_ = 0;
};

}  // namespace hongsim::render
