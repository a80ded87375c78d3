#pragma once
// Which physics steps produce video frames. Frames are scheduled by index, never by
// accumulating 1/fps: frame k shows the simulation at t_k = t0 + k / fps, k = 0 .. N-1, with
//
//     N = round(duration * fps)
//
// i.e. a frame is the START of its display interval [t_k, t_k + 1/fps): the video lasts
// exactly N / fps = duration (for duration * fps whole), its first frame is the initial
// state at t0 and the final state at t0 + duration is not a frame of its own (it would be the
// first frame of a following clip). So a 2 s clip at 30 fps has 60 frames, t = 0 .. 59/30 s.
//
// A frame is due at the first physics step whose time is within half a step of t_k (the
// step nearest t_k); if steps are longer than 1/fps several frames fall due at once and show
// the same state. The last frame, t_{N-1} <= t0 + duration - 1/(2 fps), is always reached
// by a simulation that runs to t0 + duration.
#include <cmath>
#include <stdexcept>

namespace hongsim::render {

class FrameScheduler {
 public:
  // fps > 0, duration >= 0 (s), physics_dt > 0 (s): the simulation's step.
  FrameScheduler(double fps, double duration, double physics_dt, double t0 = 0)
      : fps_(fps), t0_(t0), tolerance_(0.5 * physics_dt) {
    if (!(fps > 0) || !std::isfinite(fps)) throw std::invalid_argument("frame rate must be > 0");
    if (!(duration >= 0) || !std::isfinite(duration)) throw std::invalid_argument("duration must be >= 0");
    if (!(physics_dt > 0)) throw std::invalid_argument("physics step must be > 0");
    total_ = static_cast<long>(std::llround(duration * fps));
  }

  double fps() const { return fps_; }
  long total_frames() const { return total_; }
  long next_frame() const { return next_; }
  bool done() const { return next_ >= total_; }
  double frame_time(long k) const { return t0_ + static_cast<double>(k) / fps_; }

  // Number of frames due at simulation time t that have not been taken yet.
  long due(double t) const {
    long n = 0;
    while (next_ + n < total_ && t >= frame_time(next_ + n) - tolerance_) ++n;
    return n;
  }
  void take(long n = 1) { next_ += n; }

 private:
  double fps_, t0_, tolerance_;
  long total_ = 0;
  long next_ = 0;
};

}  // namespace hongsim::render
