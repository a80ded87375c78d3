#pragma once
// H.264 MP4 from raw frames: pipes RGB24 into an ffmpeg child process
//   ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - -c:v libx264 -pix_fmt yuv420p
//          -preset veryfast -crf 23 -movflags +faststart -f mp4 OUT.tmp.PID
// and renames the temporary file to OUT only when ffmpeg has exited cleanly after the last
// frame. A video at OUT is therefore always complete: on an error, an exception unwinding
// or destruction without finish(), ffmpeg is killed and the temporary file deleted; on
// SIGINT/SIGTERM/SIGHUP (when the program has no handler of its own) the temporary files
// are deleted before the process dies; if the process is killed outright (SIGKILL) ffmpeg
// dies with it (PR_SET_PDEATHSIG) and only the OUT.tmp.PID file can remain, never OUT.
//
// PR_SET_PDEATHSIG fires when the THREAD that created the writer exits: create, use and
// finish a writer on one thread (as the renderer needs anyway).
//
// The process ignores SIGPIPE once a writer exists (a dead ffmpeg then shows up as a write
// error with ffmpeg's own message instead of killing the simulation).
#include <filesystem>
#include <string>

#include "render/image.h"

namespace hongsim::render {

struct VideoFormat {
  int width = 1280, height = 720;  // even (H.264 4:2:0)
  double fps = 30;
  int crf = 23;                    // x264 constant rate factor (0 = lossless .. 51)
  std::string preset = "veryfast";
};

class VideoWriter {
 public:
  // Up-front checks that start nothing: each throws std::runtime_error with one line.
  // ffmpeg executable found on $PATH; returns its path.
  static std::filesystem::path find_ffmpeg();
  // The output's directory exists or can be created and a file can be created in it, and
  // the output path is not a directory.
  static void check_output(const std::filesystem::path& out);
  // The format is encodable (even size, fps > 0, crf 0..51).
  static void check_format(const VideoFormat& format);
  // All three, in that order.
  static void preflight(const std::filesystem::path& out, const VideoFormat& format);

  // Runs preflight() and starts ffmpeg writing to a temporary file next to `out`.
  VideoWriter(std::filesystem::path out, VideoFormat format);
  ~VideoWriter();  // without finish(): kills ffmpeg, deletes the temporary file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one frame (width x height RGB, top row first). Throws with ffmpeg's message if
  // ffmpeg has stopped; the writer is then closed and the temporary file gone.
  void write_frame(const RgbImage& frame);
  void write_frame(const unsigned char* rgb);  // width * height * 3 bytes

  // Closes the stream, waits for ffmpeg, and renames the file into place. Throws (and
  // deletes the temporary file) if ffmpeg failed or no frame was written.
  void finish();

  long frames_written() const { return frames_; }
  const std::filesystem::path& path() const { return out_; }
  const std::filesystem::path& temp_path() const { return temp_; }
  const VideoFormat& format() const { return format_; }

 private:
  void abort_child();
  [[noreturn]] void fail(const std::string& what);
  std::string ffmpeg_log_tail() const;

  std::filesystem::path out_, temp_;
  VideoFormat format_;
  int pid_ = -1;
  int pipe_fd_ = -1;
  int log_fd_ = -1;
  int cleanup_slot_ = -1;
  long frames_ = 0;
  bool finished_ = false;
};

}  // namespace hongsim::render
