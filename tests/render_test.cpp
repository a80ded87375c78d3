// Off-screen rendering and video (src/render): frame schedule, MP4 through ffmpeg checked
// with ffprobe, frames not blank and the aircraft in view, up-front errors (no ffmpeg,
// unwritable path), no partial video left behind (destroyed, stopped early, killed), the
// strobe still, and rendering leaving the physics bit-identical.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "io/atomic_file.h"
#include "physics/rotor_geometry.h"
#include "render/frame_scheduler.h"
#include "render/offscreen_renderer.h"
#include "render/overlay.h"
#include "render/png_file.h"
#include "render/strobe.h"
#include "render/video_recorder.h"
#include "render/video_writer.h"
#include "sim/hold_weld.h"
#include "sim/model.h"
#include "sim/simulation.h"

namespace fs = std::filesystem;
using namespace hongsim;
using namespace hongsim::render;

namespace {

constexpr int kW = 320, kH = 240;  // small frames keep the tests fast

struct ScratchDir {
  fs::path path;
  explicit ScratchDir(const std::string& name)
      : path(fs::temp_directory_path() / ("hongsim_render_" + std::to_string(::getpid()) + "_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Hong He held at the hover point with both rotors turning at 90 rev/s, advanced
// kinematically (time and rotor angles only): the video path without the physics cost.
struct KinematicHover {
  ModelPtr model = load_model(bundled_model("hong_he.xml"));
  DataPtr data{mj_makeData(model.get())};
  std::vector<RotorRef> rotors = find_rotors(model.get());
  mjModel* m() { return model.get(); }
  mjData* d() { return data.get(); }
  int airframe_qpos() {
    const int body = require_id(m(), mjOBJ_BODY, "airframe");
    return m()->jnt_qposadr[m()->body_jntadr[body]];
  }
  explicit KinematicHover(double x = 0) {
    const double p[3] = {x, 0, 1}, q[4] = {0, 1, 0, 0};
    hold_airframe(m(), d(), p, q);
    for (const RotorRef& r : rotors) d()->qvel[r.spin_dof] = 2 * mjPI * 90;
  }
  void advance(double dt) {
    d()->time += dt;
    for (const RotorRef& r : rotors) d()->qpos[r.spin_qpos] += d()->qvel[r.spin_dof] * dt;
  }
};

std::string run(const std::string& command) {
  std::string out;
  std::FILE* p = ::popen(command.c_str(), "r");
  if (!p) return out;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  ::pclose(p);
  return out;
}

struct ProbeResult {
  long frames = -1;
  int width = 0, height = 0;
  std::string codec;
};

// ffprobe decodes every frame (-count_frames), so a truncated or corrupt file fails here.
ProbeResult ffprobe(const fs::path& video) {
  const std::string out = run("ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                              "stream=nb_read_frames,width,height,codec_name -of default=noprint_wrappers=1 '" +
                              video.string() + "' 2>&1");
  ProbeResult r;
  std::size_t at = 0;
  while (at < out.size()) {
    const std::size_t nl = out.find('\n', at);
    const std::string line = out.substr(at, nl == std::string::npos ? std::string::npos : nl - at);
    at = nl == std::string::npos ? out.size() : nl + 1;
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (key == "nb_read_frames") r.frames = std::atol(value.c_str());
    if (key == "width") r.width = std::atoi(value.c_str());
    if (key == "height") r.height = std::atoi(value.c_str());
    if (key == "codec_name") r.codec = value;
  }
  return r;
}

// Decodes frame `index` of a video to an RgbImage (through a PNG written by ffmpeg).
RgbImage decode_frame(const fs::path& video, int index, const fs::path& dir) {
  const fs::path png = dir / ("frame" + std::to_string(index) + ".png");
  run("ffmpeg -v error -y -i '" + video.string() + "' -vf 'select=eq(n\\," + std::to_string(index) +
      ")' -vframes 1 '" + png.string() + "' 2>&1");
  return read_png(png);
}

double variance(const RgbImage& img) {
  double sum = 0, sum2 = 0;
  const double n = static_cast<double>(img.pixels.size());
  for (unsigned char v : img.pixels) {
    sum += v;
    sum2 += double(v) * v;
  }
  return sum2 / n - (sum / n) * (sum / n);
}

// Mean absolute RGB difference of two images over the box [x0,x1) x [y0,y1).
double mean_abs_diff(const RgbImage& a, const RgbImage& b, int x0, int y0, int x1, int y1) {
  x0 = std::max(0, x0), y0 = std::max(0, y0), x1 = std::min(a.width, x1), y1 = std::min(a.height, y1);
  double sum = 0;
  long n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c, ++n) sum += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
  return n ? sum / n : 0;
}

VideoOptions small_video(const fs::path& out, double seconds) {
  VideoOptions o;
  o.out = out;
  o.duration = seconds;
  o.fps = 30;
  o.render.width = kW;
  o.render.height = kH;
  o.render.camera.name = "lab";
  return o;
}

// Records `seconds` of the kinematic hover; returns the scheduler's promise.
long record_hover(const fs::path& out, double seconds, const std::string& camera = "lab") {
  KinematicHover s;
  VideoOptions o = small_video(out, seconds);
  o.render.camera.name = camera;
  VideoRecorder rec(s.m(), o);
  rec.overlay().experiment = "render_test";
  rec.overlay().actuation = "SEA";
  const double dt = 1e-3;
  rec.on_step(s.m(), s.d());
  for (long i = 0, n = std::lround(seconds / dt); i < n; ++i) {
    s.advance(dt);
    rec.on_step(s.m(), s.d());
  }
  rec.finish();
  return rec.schedule().total_frames();
}

std::string one_line_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// ---- Frame schedule ---------------------------------------------------------------------

TEST(RenderFrameScheduler, FrameCountIsRoundDurationTimesFpsAndFramesAreNearTheirTimes) {
  for (double duration : {2.0, 2.01, 2.02, 1.0 / 3.0, 0.5, 7.25}) {
    for (double fps : {30.0, 25.0, 60.0, 29.97}) {
      const double dt = 1e-4;
      FrameScheduler s(fps, duration, dt);
      const long promised = std::lround(duration * fps);
      ASSERT_EQ(s.total_frames(), promised);
      long rendered = 0;
      double t = 0;
      auto check = [&] {
        const long n = s.due(t);
        for (long k = 0; k < n; ++k)
          EXPECT_LE(std::fabs(t - s.frame_time(s.next_frame() + k)), 0.5 * dt + 1e-12) << duration << " " << fps;
        s.take(n);
        rendered += n;
      };
      check();  // before the first step: frame 0 is the initial state
      for (long i = 0, steps = std::lround(duration / dt); i < steps; ++i) {
        t += dt;  // accumulated like mjData::time
        check();
      }
      EXPECT_EQ(rendered, promised) << "duration " << duration << " fps " << fps;
      EXPECT_TRUE(s.done());
    }
  }
}

TEST(RenderFrameScheduler, StepsOverAFrameRepeatFramesInsteadOfDroppingThem) {
  FrameScheduler s(30, 1.0, 0.1);
  long rendered = s.due(0);
  s.take(rendered);
  for (int i = 1; i <= 10; ++i) {
    const long n = s.due(0.1 * i);
    s.take(n);
    rendered += n;
  }
  EXPECT_EQ(rendered, 30);
}

TEST(RenderOverlay, FormatsTheFieldsTheCallerSet) {
  OverlayInfo info;
  info.experiment = "figure8";
  info.actuation = "SEA";
  info.time_s = 1.5;
  info.attitude_error_rad = std::array<double, 3>{0.01, -0.02, 0.5};
  info.rotor_speed_rev_s = {90, 91};
  info.fps = 30;
  const OverlayColumns c = format_overlay(info);
  EXPECT_NE(c.labels.find("experiment\nactuation\ntime\natt. error\nrotors"), std::string::npos) << c.labels;
  EXPECT_NE(c.values.find("1.500 s"), std::string::npos);
  EXPECT_NE(c.values.find("yaw +28.6 deg"), std::string::npos) << c.values;
  EXPECT_NE(c.values.find("3.02 rev/frame"), std::string::npos) << c.values;
  EXPECT_EQ(c.labels.find("pos. error"), std::string::npos);
}

// ---- Video -------------------------------------------------------------------------------

TEST(RenderVideo, ShortClipDecodesWithThePromisedFrameCountAndSizeNotBlankAircraftInView) {
  ScratchDir dir("clip");
  const fs::path out = dir.path / "clip.mp4";
  const long promised = record_hover(out, 2.0);
  EXPECT_EQ(promised, 60);
  ASSERT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(io::temp_path_for(out)));

  const ProbeResult p = ffprobe(out);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.width, kW);
  EXPECT_EQ(p.height, kH);
  EXPECT_EQ(p.frames, promised);

  // Not blank: first, middle and last frames have real contrast.
  const RgbImage first = decode_frame(out, 0, dir.path);
  const RgbImage middle = decode_frame(out, 30, dir.path);
  const RgbImage last = decode_frame(out, 59, dir.path);
  ASSERT_EQ(middle.width, kW);
  ASSERT_EQ(middle.height, kH);
  for (const RgbImage* f : {&first, &middle, &last}) EXPECT_GT(variance(*f), 200.0);

  // Aircraft in view: project its centre of mass with the renderer's camera and compare the
  // decoded frame with a render of the same scene with the aircraft moved far away.
  KinematicHover with(0), without(1000);
  RenderOptions o;
  o.width = kW;
  o.height = kH;
  OffscreenRenderer r(with.m(), o);
  r.render(with.d());
  double px = 0, py = 0;
  const double* com = with.d()->qpos + with.airframe_qpos();
  ASSERT_TRUE(r.project(com, &px, &py));
  EXPECT_GT(px, 0.2 * kW);
  EXPECT_LT(px, 0.8 * kW);
  EXPECT_GT(py, 0.2 * kH);
  EXPECT_LT(py, 0.8 * kH);
  const RgbImage empty = r.render(without.d());
  const int half = 12;  // px: ~ a third of the aircraft's size at 4 m in 320x240
  const int x = int(px), y = int(py);
  const double in_box = mean_abs_diff(middle, empty, x - half, y - half, x + half, y + half);
  const double far_box = mean_abs_diff(middle, empty, 0, kH - 2 * half, 2 * half, kH);  // floor, bottom-left
  EXPECT_GT(in_box, 25.0) << "aircraft region differs little from the empty scene";
  EXPECT_LT(far_box, 8.0) << "the background away from the aircraft should match";
}

TEST(RenderVideo, ChaseCameraKeepsTheAircraftInTheMiddle) {
  KinematicHover with(2.0), without(1000);  // 2 m away from the lab's hover point
  RenderOptions o;
  o.width = kW;
  o.height = kH;
  o.camera.name = "chase";
  OffscreenRenderer r(with.m(), o);
  const RgbImage a = r.render(with.d());
  double px = 0, py = 0;
  ASSERT_TRUE(r.project(with.d()->qpos + with.airframe_qpos(), &px, &py));
  EXPECT_NEAR(px, kW / 2.0, 2.0);
  EXPECT_NEAR(py, kH / 2.0, 2.0);
  // Same camera placement with no aircraft: the tracking camera follows the body, so put the
  // empty scene's aircraft 1000 m away and keep the image of the first render's region.
  const RgbImage empty = r.render(without.d());
  EXPECT_GT(mean_abs_diff(a, empty, int(px) - 20, int(py) - 20, int(px) + 20, int(py) + 20), 25.0);
}

TEST(RenderVideo, UnknownCameraIsAOneLineErrorNamingTheChoices) {
  ScratchDir dir("camera");
  KinematicHover s;
  VideoOptions o = small_video(dir.path / "x.mp4", 1);
  o.render.camera.name = "nose";
  const std::string e = one_line_error([&] { VideoRecorder rec(s.m(), o); });
  EXPECT_NE(e.find("unknown camera 'nose'"), std::string::npos) << e;
  EXPECT_NE(e.find("lab"), std::string::npos) << e;
  EXPECT_NE(e.find("chase"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(RenderVideo, MissingFfmpegIsAOneLineErrorBeforeAnyRendering) {
  ScratchDir dir("noffmpeg");
  KinematicHover s;
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", "", 1);
  const auto start = std::chrono::steady_clock::now();
  const std::string e = one_line_error([&] { VideoRecorder rec(s.m(), small_video(dir.path / "x.mp4", 1)); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_NE(e.find("ffmpeg not found"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  EXPECT_LT(seconds, 0.5) << "the check must come before the renderer is built";
  EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(RenderVideo, UnwritablePathIsAOneLineErrorBeforeAnyRendering) {
  ScratchDir dir("unwritable");
  KinematicHover s;
  // A regular file where a directory should be: fails even for root (unlike chmod).
  io::write_file_atomically(dir.path / "file", "x");
  const std::string e = one_line_error([&] { VideoRecorder rec(s.m(), small_video(dir.path / "file" / "x.mp4", 1)); });
  EXPECT_NE(e.find("video: cannot create directory"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  const std::string e2 = one_line_error([&] { VideoRecorder rec(s.m(), small_video(dir.path, 1)); });
  EXPECT_NE(e2.find("is a directory"), std::string::npos) << e2;
  const std::string e3 = one_line_error([&] {
    VideoOptions o = small_video(dir.path / "odd.mp4", 1);
    o.render.width = 321;
    VideoRecorder rec(s.m(), o);
  });
  EXPECT_NE(e3.find("even"), std::string::npos) << e3;
  StrobeOptions so;
  so.out = dir.path / "file" / "x.png";
  const std::string e4 = one_line_error([&] { StrobeRecorder strobe(s.m(), so); });
  EXPECT_NE(e4.find("strobe: cannot create directory"), std::string::npos) << e4;
}

TEST(RenderVideo, NoVideoIsLeftWhenTheRecorderIsDestroyedOrTheRunStopsEarly) {
  ScratchDir dir("partial");
  KinematicHover s;
  const fs::path out = dir.path / "partial.mp4";
  {
    VideoRecorder rec(s.m(), small_video(out, 1.0));
    for (int i = 0; i < 300; ++i) {  // 0.3 s of the promised 1 s
      s.advance(1e-3);
      rec.on_step(s.m(), s.d());
    }
    EXPECT_GT(rec.frames_written(), 5);
    EXPECT_TRUE(fs::exists(io::temp_path_for(out)));
    // e.g. an exception unwinding the runner: no finish()
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(io::temp_path_for(out)));
  {
    VideoRecorder rec(s.m(), small_video(out, 1.0));
    for (int i = 0; i < 300; ++i) {
      s.advance(1e-3);
      rec.on_step(s.m(), s.d());
    }
    const std::string e = one_line_error([&] { rec.finish(); });
    EXPECT_NE(e.find("stopped before frame"), std::string::npos) << e;
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(io::temp_path_for(out)));
}

TEST(RenderVideo, AFlightItsScenarioEndedEarlyKeepsTheFramesItHas) {
  // stop_at_speed: the flight was meant to end there, the video ends with it.
  ScratchDir dir("ended_early");
  KinematicHover s;
  const fs::path out = dir.path / "early.mp4";
  long written = 0;
  {
    VideoRecorder rec(s.m(), small_video(out, 1.0));
    for (int i = 0; i < 300; ++i) {
      s.advance(1e-3);
      rec.on_step(s.m(), s.d());
    }
    written = rec.frames_written();
    rec.finish(/*flight_ended_early=*/true);
  }
  ASSERT_TRUE(fs::exists(out));
  EXPECT_FALSE(fs::exists(io::temp_path_for(out)));
  EXPECT_EQ(ffprobe(out).frames, written);
  EXPECT_GT(written, 5);
}

// Child side of the kill test below: records until killed. Skipped unless started by it.
TEST(RenderKillChild, RecordsUntilKilled) {
  const char* out = std::getenv("HONGSIM_RENDER_KILL_CHILD_OUT");
  if (!out) GTEST_SKIP() << "helper process of RenderVideo.KilledMidwayLeavesNoFinalFile";
  KinematicHover s;
  VideoRecorder rec(s.m(), small_video(out, 600.0));
  for (;;) {
    s.advance(1.0 / 30);
    rec.on_step(s.m(), s.d());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

namespace {

// Starts this test binary as the recording child, waits until ffmpeg has written part of
// the temporary file, sends `sig`, and returns the child's pid (already reaped).
pid_t record_and_kill(const fs::path& out, int sig) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("HONGSIM_RENDER_KILL_CHILD_OUT", out.c_str(), 1);
    const int devnull = ::open("/dev/null", O_WRONLY);
    ::dup2(devnull, 1);
    ::execl(self.c_str(), self.c_str(), "--gtest_filter=RenderKillChild.RecordsUntilKilled", (char*)nullptr);
    ::_exit(127);
  }
  fs::path temp = out;
  temp += ".tmp." + std::to_string(pid);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::error_code ec;
  while (std::chrono::steady_clock::now() < deadline && !fs::exists(temp, ec))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_TRUE(fs::exists(temp)) << "the child never started ffmpeg on " << temp;
  std::this_thread::sleep_for(std::chrono::milliseconds(800));  // some frames into the video
  ::kill(pid, sig);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status)) << "child status " << status;
  return pid;
}

}  // namespace

TEST(RenderVideo, KilledMidwayLeavesNoFinalFile) {
  ScratchDir dir("killed");
  const fs::path out = dir.path / "killed.mp4";
  // SIGKILL: nothing can run; ffmpeg dies with the recorder (PR_SET_PDEATHSIG) and at most
  // the temporary file remains, never a file at the final path.
  const pid_t pid = record_and_kill(out, SIGKILL);
  EXPECT_FALSE(fs::exists(out));
  fs::path temp = out;
  temp += ".tmp." + std::to_string(pid);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_FALSE(fs::exists(out)) << "ffmpeg must not outlive the recorder and finish the file";
  fs::remove(temp);
  // SIGTERM (Ctrl-C, a job timeout): the temporary file is removed too.
  const pid_t pid2 = record_and_kill(out, SIGTERM);
  fs::path temp2 = out;
  temp2 += ".tmp." + std::to_string(pid2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(temp2));
}

// ---- Strobe ------------------------------------------------------------------------------

TEST(RenderStrobe, StillShowsTheAircraftAtEachInstantOverAFadedBackground) {
  ScratchDir dir("strobe");
  KinematicHover s;
  StrobeOptions o;
  o.out = dir.path / "strobe.png";
  o.instants = 3;
  o.t_start = 0;
  o.t_end = 1.0;
  o.render.width = kW;
  o.render.height = kH;
  StrobeRecorder strobe(s.m(), o);
  const int q = s.airframe_qpos();
  const double dt = 1e-3;
  strobe.on_step(s.m(), s.d());
  for (int i = 0; i < 1000; ++i) {  // fly 1.5 m along x
    s.advance(dt);
    s.d()->qpos[q] += 1.5 * dt;
    strobe.on_step(s.m(), s.d());
  }
  EXPECT_EQ(strobe.instants_captured(), 3);
  strobe.finish();
  const RgbImage img = read_png(o.out);
  ASSERT_EQ(img.width, kW);
  ASSERT_EQ(img.height, kH);
  EXPECT_GT(variance(img), 200.0);
  // Each instant's aircraft is drawn unfaded (dark parts remain), the background is faded
  // towards white (no pixel of the floor darker than the fade allows).
  OffscreenRenderer& r = strobe.renderer();  // its scene camera: the strobe's overview
  for (double x : {0.0, 0.75, 1.5}) {
    const double p[3] = {x, 0, 1};
    double px, py;
    ASSERT_TRUE(r.project(p, &px, &py));
    int darkest = 255;
    for (int y = int(py) - 6; y <= int(py) + 6; ++y)
      for (int xx = int(px) - 6; xx <= int(px) + 6; ++xx)
        if (xx >= 0 && y >= 0 && xx < kW && y < kH) darkest = std::min<int>(darkest, img.at(xx, y)[0]);
    EXPECT_LT(darkest, 120) << "no unfaded aircraft near x = " << x;
  }
  int corner_min = 255;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) corner_min = std::min<int>(corner_min, img.at(x, y)[0]);
  EXPECT_GE(corner_min, int(255 * o.fade) - 1) << "background corner not faded";
}

// ---- Rendering never changes the physics -------------------------------------------------

TEST(RenderPhysics, RecordingLeavesTheSimulationBitIdentical) {
  ScratchDir dir("identical");
  auto run_sim = [&](bool record) {
    auto sim = std::make_unique<Simulation>(load_model(bundled_model("hong_he.xml")), "render_identity");
    mjModel* m = sim->mutable_model();
    mjData* d = sim->data();
    const double p[3] = {0, 0, 1}, q[4] = {0, 1, 0, 0};
    hold_airframe(m, d, p, q);
    for (int r = 0; r < sim->n_rotors(); ++r) sim->set_throttle(r, 0.56);
    std::unique_ptr<VideoRecorder> rec;
    if (record) rec = std::make_unique<VideoRecorder>(m, small_video(dir.path / "identity.mp4", 0.2));
    if (rec) rec->on_step(m, d);
    for (int i = 0; i < 2000; ++i) {
      sim->step();
      if (rec) rec->on_step(m, d);
    }
    if (rec) {
      EXPECT_EQ(rec->frames_written(), 6);
      rec->finish();
    }
    std::vector<double> state(d->qpos, d->qpos + m->nq);
    state.insert(state.end(), d->qvel, d->qvel + m->nv);
    state.insert(state.end(), d->act, d->act + m->na);
    state.insert(state.end(), d->userdata, d->userdata + m->nuserdata);
    state.insert(state.end(), d->qacc, d->qacc + m->nv);
    state.push_back(d->time);
    return state;
  };
  const std::vector<double> plain = run_sim(false), recorded = run_sim(true);
  ASSERT_EQ(plain.size(), recorded.size());
  EXPECT_EQ(std::memcmp(plain.data(), recorded.data(), plain.size() * sizeof(double)), 0);
  EXPECT_TRUE(fs::exists(dir.path / "identity.mp4"));
}
