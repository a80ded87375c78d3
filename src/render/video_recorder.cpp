#include "render/video_recorder.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace hongsim::render {
namespace {

VideoFormat format_of(const VideoOptions& o) {
  VideoFormat f;
  f.width = o.render.width;
  f.height = o.render.height;
  f.fps = o.fps;
  f.crf = o.crf;
  f.preset = o.preset;
  return f;
}

FrameScheduler make_schedule(const mjModel* m, const VideoOptions& o) {
  // Checks in the order a user can fix them: the output, ffmpeg, the format.
  VideoWriter::check_output(o.out);
  VideoWriter::find_ffmpeg();
  VideoWriter::check_format(format_of(o));
  if (!(o.duration > 0)) throw std::runtime_error("video: duration must be > 0 s");
  return FrameScheduler(o.fps, o.duration, m->opt.timestep, o.t0);
}

}  // namespace

void VideoRecorder::preflight(const mjModel* m, const VideoOptions& options) {
  const FrameScheduler schedule = make_schedule(m, options);
  if (schedule.total_frames() < 1)
    throw std::runtime_error("video: " + std::to_string(options.duration) + " s at " + std::to_string(options.fps) +
                             " fps is less than one frame");
  check_render_options(m, options.render);
}

VideoRecorder::VideoRecorder(const mjModel* m, VideoOptions options)
    : m_(m), options_(std::move(options)), schedule_(make_schedule(m_, options_)) {
  preflight(m_, options_);
  renderer_ = std::make_unique<OffscreenRenderer>(m_, options_.render);  // OSMesa + camera
  writer_ = std::make_unique<VideoWriter>(options_.out, format_of(options_));
  frame_info_.rotor_speed_rev_s.reserve(static_cast<std::size_t>(renderer_->rotors().n_rotors()));
}

VideoRecorder::~VideoRecorder() = default;

void VideoRecorder::on_step(const mjModel* m, const mjData* d) {
  const long n = schedule_.due(d->time);
  if (n == 0) return;
  if (m != m_) throw std::logic_error("video: on_step with a different mjModel than the recorder was built for");
  const auto start = std::chrono::steady_clock::now();
  frame_info_ = overlay_;
  // Time since frame 0 (the flight time of a scenario run) unless the caller set one.
  if (!frame_info_.time_s) frame_info_.time_s = d->time - options_.t0;
  frame_info_.rotor_speed_rev_s = renderer_->rotors().speeds_rev_s(d);
  frame_info_.fps = options_.fps;
  const RgbImage& frame = renderer_->render(d, &frame_info_);
  render_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (long i = 0; i < n; ++i) writer_->write_frame(frame);
  schedule_.take(n);
}

void VideoRecorder::finish(bool flight_ended_early) {
  if (!schedule_.done() && !flight_ended_early) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "the simulation stopped before frame %ld of %ld (t = %.4f s); no video written",
                  schedule_.next_frame() + 1, schedule_.total_frames(), schedule_.frame_time(schedule_.next_frame()));
    writer_.reset();  // kills ffmpeg, deletes the temporary file
    throw std::runtime_error("video: " + options_.out.string() + ": " + buf);
  }
  writer_->finish();
}

}  // namespace hongsim::render
