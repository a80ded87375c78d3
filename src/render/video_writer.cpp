#include "render/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "io/atomic_file.h"
#include "render/output_path.h"

namespace hongsim::render {
namespace fs = std::filesystem;
namespace {

// ---- Temporary files deleted on SIGINT/SIGTERM/SIGHUP ------------------------------------
// Fixed slots of heap strings, read by the signal handler with atomic loads only.
constexpr int kCleanupSlots = 32;
std::atomic<char*> g_cleanup[kCleanupSlots];
const int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP};

void cleanup_and_reraise(int sig) {
  for (auto& slot : g_cleanup) {
    char* p = slot.exchange(nullptr);
    if (p) ::unlink(p);
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

void install_signal_handlers_once() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction old {};
    if (::sigaction(SIGPIPE, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) ::signal(SIGPIPE, SIG_IGN);
    for (int sig : kCleanupSignals) {
      // Leave signals alone that the program handles or ignores itself.
      if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
      struct sigaction sa {};
      sa.sa_handler = cleanup_and_reraise;
      sigemptyset(&sa.sa_mask);
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

int register_cleanup(const fs::path& p) {
  char* copy = ::strdup(p.c_str());
  if (!copy) return -1;
  for (int i = 0; i < kCleanupSlots; ++i) {
    char* expected = nullptr;
    if (g_cleanup[i].compare_exchange_strong(expected, copy)) return i;
  }
  std::free(copy);
  return -1;  // too many open videos: still correct, just no signal-time cleanup
}

void unregister_cleanup(int slot) {
  if (slot < 0) return;
  std::free(g_cleanup[slot].exchange(nullptr));
}

std::string errno_text(int err) { return std::strerror(err); }

std::string fps_text(double fps) {
  char buf[32];
  if (std::fabs(fps - std::round(fps)) < 1e-9) std::snprintf(buf, sizeof buf, "%.0f", fps);
  else std::snprintf(buf, sizeof buf, "%.9g", fps);
  return buf;
}

}  // namespace

fs::path VideoWriter::find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    start = end + 1;
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "ffmpeg";
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  throw std::runtime_error("video: ffmpeg not found on PATH (install the Debian package 'ffmpeg')");
}

void VideoWriter::check_output(const fs::path& out) { check_output_path(out, "video"); }

void VideoWriter::check_format(const VideoFormat& f) {
  if (f.width <= 0 || f.height <= 0 || f.width % 2 || f.height % 2)
    throw std::runtime_error("video: size " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                             " must be positive and even (H.264 4:2:0)");
  if (!(f.fps > 0) || f.fps > 1000) throw std::runtime_error("video: fps must be in (0, 1000]");
  if (f.crf < 0 || f.crf > 51) throw std::runtime_error("video: crf must be 0..51");
}

void VideoWriter::preflight(const fs::path& out, const VideoFormat& format) {
  find_ffmpeg();
  check_output(out);
  check_format(format);
}

VideoWriter::VideoWriter(fs::path out, VideoFormat format)
    : out_(std::move(out)), temp_(io::temp_path_for(out_)), format_(std::move(format)) {
  const fs::path ffmpeg = find_ffmpeg();
  check_output(out_);
  check_format(format_);
  install_signal_handlers_once();

  const std::string size = std::to_string(format_.width) + "x" + std::to_string(format_.height);
  const std::vector<std::string> args = {
      ffmpeg.string(), "-hide_banner", "-loglevel", "error", "-y",
      "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-r", fps_text(format_.fps), "-i", "-",
      "-an", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-preset", format_.preset,
      "-crf", std::to_string(format_.crf), "-movflags", "+faststart", "-f", "mp4", temp_.string()};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  // ffmpeg's stderr goes to an anonymous file, read back for error messages.
  std::FILE* log = std::tmpfile();
  if (!log) throw std::runtime_error("video: cannot create a log file: " + errno_text(errno));
  log_fd_ = ::dup(::fileno(log));
  std::fclose(log);
  ::fcntl(log_fd_, F_SETFD, FD_CLOEXEC);

  int data[2], status[2];
  if (::pipe2(data, O_CLOEXEC) != 0) {
    ::close(log_fd_);
    throw std::runtime_error("video: pipe: " + errno_text(errno));
  }
  if (::pipe2(status, O_CLOEXEC) != 0) {
    ::close(data[0]);
    ::close(data[1]);
    ::close(log_fd_);
    throw std::runtime_error("video: pipe: " + errno_text(errno));
  }
  const int devnull = ::open("/dev/null", O_RDWR | O_CLOEXEC);
  const pid_t parent = ::getpid();
  cleanup_slot_ = register_cleanup(temp_);
  pid_ = ::fork();
  if (pid_ == 0) {
    // Child: async-signal-safe calls only, then exec.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::setpgid(0, 0);  // a Ctrl-C on the terminal goes to hongsim, which decides
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::signal(SIGPIPE, SIG_DFL);
    ::dup2(data[0], 0);
    ::dup2(devnull, 1);
    ::dup2(log_fd_, 2);
    ::execv(argv[0], argv.data());
    const int err = errno;
    (void)!::write(status[1], &err, sizeof err);
    ::_exit(127);
  }
  const int fork_errno = errno;
  ::close(data[0]);
  ::close(status[1]);
  if (devnull >= 0) ::close(devnull);
  if (pid_ < 0) {
    ::close(data[1]);
    ::close(status[0]);
    ::close(log_fd_);
    unregister_cleanup(cleanup_slot_);
    throw std::runtime_error("video: cannot start ffmpeg: " + errno_text(fork_errno));
  }
  pipe_fd_ = data[1];
  // exec succeeded iff the status pipe closes without data (O_CLOEXEC).
  int exec_errno = 0;
  ssize_t n;
  do n = ::read(status[0], &exec_errno, sizeof exec_errno);
  while (n < 0 && errno == EINTR);
  ::close(status[0]);
  if (n > 0) {
    abort_child();
    ::close(log_fd_);
    throw std::runtime_error("video: cannot run " + ffmpeg.string() + ": " + errno_text(exec_errno));
  }
}

VideoWriter::~VideoWriter() {
  if (!finished_) abort_child();
  if (log_fd_ >= 0) ::close(log_fd_);
}

void VideoWriter::abort_child() {
  if (pipe_fd_ >= 0) {
    ::close(pipe_fd_);
    pipe_fd_ = -1;
  }
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {}
    pid_ = -1;
  }
  ::unlink(temp_.c_str());
  unregister_cleanup(cleanup_slot_);
  cleanup_slot_ = -1;
  finished_ = true;
}

std::string VideoWriter::ffmpeg_log_tail() const {
  if (log_fd_ < 0) return "";
  std::string text;
  char buf[4096];
  ssize_t n;
  off_t at = 0;
  while ((n = ::pread(log_fd_, buf, sizeof buf, at)) > 0) {
    text.append(buf, static_cast<std::size_t>(n));
    at += n;
    if (text.size() > (1u << 20)) break;
  }
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
  const std::size_t nl = text.find_last_of('\n');
  return nl == std::string::npos ? text : text.substr(nl + 1);
}

void VideoWriter::fail(const std::string& what) {
  abort_child();
  throw std::runtime_error("video: " + out_.string() + ": " + what);
}

void VideoWriter::write_frame(const RgbImage& frame) {
  if (frame.width != format_.width || frame.height != format_.height)
    throw std::invalid_argument("video: frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                ", the video " + std::to_string(format_.width) + "x" + std::to_string(format_.height));
  write_frame(frame.pixels.data());
}

void VideoWriter::write_frame(const unsigned char* rgb) {
  if (finished_ || pipe_fd_ < 0) throw std::logic_error("video: write_frame after finish or failure");
  std::size_t left = std::size_t(format_.width) * std::size_t(format_.height) * 3;
  while (left > 0) {
    const ssize_t n = ::write(pipe_fd_, rgb, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      // Let ffmpeg finish dying so its message is in the log.
      ::close(pipe_fd_);
      pipe_fd_ = -1;
      int st = 0;
      while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {}
      pid_ = -1;
      const std::string tail = ffmpeg_log_tail();
      fail("ffmpeg stopped after " + std::to_string(frames_) + " frames (" +
           (tail.empty() ? errno_text(err) : tail) + ")");
    }
    rgb += n;
    left -= static_cast<std::size_t>(n);
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (finished_) throw std::logic_error("video: finish called twice or after a failure");
  if (frames_ == 0) fail("no frames were written");
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  int st = 0;
  pid_t r;
  do r = ::waitpid(pid_, &st, 0);
  while (r < 0 && errno == EINTR);
  pid_ = -1;
  if (r < 0 || !WIFEXITED(st) || WEXITSTATUS(st) != 0) {
    const std::string tail = ffmpeg_log_tail();
    std::string why = WIFSIGNALED(st) ? "killed by signal " + std::to_string(WTERMSIG(st))
                                      : "exit status " + std::to_string(WEXITSTATUS(st));
    fail("ffmpeg failed (" + why + (tail.empty() ? "" : ": " + tail) + ")");
  }
  finished_ = true;
  unregister_cleanup(cleanup_slot_);
  cleanup_slot_ = -1;
  io::commit_temp_file(temp_, out_);  // fsync + rename; removes the temporary on failure
}

}  // namespace hongsim::render
