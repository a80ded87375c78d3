// `hongsim render-demo`: a temporary subcommand that exercises the off-screen video path
// until `hongsim run --video` exists. Hong He is held on the weld with both rotors at the
// hover throttle (open loop, no flight software), either in place at 1 m or carried along
// the paper's 2 m x 1 m figure of eight, and recorded to MP4 (and optionally a strobe PNG).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "render/render_bench.h"
#include "render/strobe.h"
#include "render/video_recorder.h"
#include "sim/hold_weld.h"
#include "sim/model.h"
#include "sim/progress.h"
#include "sim/simulation.h"

namespace hongsim::cli {
namespace {

struct DemoArgs {
  std::string out = "renders/render-demo.mp4";
  std::string strobe;
  std::string camera = "lab";
  std::string path = "hover";
  std::string strobe_camera = "overview";
  double seconds = 4, fps = 30, preroll = 0.5, throttle = 0.56;
  int width = 1280, height = 720, msaa = 4, strobe_instants = 8;
  bool no_shadows = false, quiet = false, bench = false;
};

// Weld target of the scripted motion at time s after the start of the recording: hover at
// (0, 0, 1) tail down, or the figure of eight x = sin(w s), y = 0.5 sin(2 w s), period 5 s,
// yawing so that body x (the hover "forward") follows the horizontal velocity.
void scripted_target(const std::string& path, double s, double p_W[3], double q_WB[4]) {
  const double q_hover[4] = {0, 1, 0, 0};
  p_W[0] = 0, p_W[1] = 0, p_W[2] = 1;
  if (path == "hover") {
    mju_copy4(q_WB, q_hover);
    return;
  }
  const double w = 2 * mjPI / 5.0;
  p_W[0] = std::sin(w * s);
  p_W[1] = 0.5 * std::sin(2 * w * s);
  const double yaw = std::atan2(std::cos(2 * w * s), std::cos(w * s));  // atan2(vy, vx)
  const double q_yaw[4] = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  mju_mulQuat(q_WB, q_yaw, q_hover);
}

void run_demo(const DemoArgs& a) {
  if (a.path != "hover" && a.path != "figure8")
    throw std::runtime_error("render-demo: --path must be hover or figure8");
  auto sim = std::make_unique<Simulation>(load_model(bundled_model("hong_he.xml")), "render-demo");
  mjModel* m = sim->mutable_model();
  mjData* d = sim->data();
  const double t0 = a.preroll;

  // Every check (output paths, ffmpeg, size, camera, OSMesa) happens here, before stepping.
  render::VideoOptions vo;
  vo.out = a.out;
  vo.duration = a.seconds;
  vo.t0 = t0;
  vo.fps = a.fps;
  vo.render.width = a.width;
  vo.render.height = a.height;
  vo.render.camera.name = a.camera;
  vo.render.quality.shadows = !a.no_shadows;
  vo.render.quality.msaa_samples = a.msaa;
  render::StrobeOptions so;
  if (!a.strobe.empty()) {
    so.out = a.strobe;
    so.instants = a.strobe_instants;
    so.t_start = t0;
    so.t_end = t0 + a.seconds;
    so.render.width = a.width;
    so.render.height = a.height;
    so.render.quality = vo.render.quality;
    if (a.strobe_camera != "overview") so.render.camera.name = a.strobe_camera;
  }
  render::VideoRecorder::preflight(m, vo);
  if (!a.strobe.empty()) render::StrobeRecorder::preflight(m, so);
  render::VideoRecorder video(m, vo);
  std::unique_ptr<render::StrobeRecorder> strobe;
  if (!a.strobe.empty()) strobe = std::make_unique<render::StrobeRecorder>(m, so);

  double p_W[3], q_WB[4];
  scripted_target(a.path, 0, p_W, q_WB);
  hold_airframe(m, d, p_W, q_WB);
  for (int r = 0; r < sim->n_rotors(); ++r) sim->set_throttle(r, a.throttle);

  render::OverlayInfo& text = video.overlay();
  text.experiment = "render-demo: " + a.path + " on the weld";
  char actuation[64];
  std::snprintf(actuation, sizeof actuation, "open loop, C = %.2f (no flight software)", a.throttle);
  text.actuation = actuation;

  const int airframe = require_id(m, mjOBJ_BODY, "airframe");
  const int qadr = m->jnt_qposadr[m->body_jntadr[airframe]];
  const double dt = m->opt.timestep;
  const long steps = std::llround((t0 + a.seconds) / dt);
  Progress progress("render-demo", static_cast<int>(video.schedule().total_frames()), a.quiet);
  const auto start = std::chrono::steady_clock::now();
  auto record = [&] {
    if (d->time < t0 - dt) return;
    if (video.frame_due(d->time)) {
      double target_p[3], target_q[4], e_att[3];
      scripted_target(a.path, std::max(0.0, d->time - t0), target_p, target_q);
      mju_subQuat(e_att, d->qpos + qadr + 3, target_q);  // target * quat(e) = actual, target frame
      text.attitude_error_rad = std::array<double, 3>{e_att[0], e_att[1], e_att[2]};
      text.position_error_m = std::array<double, 3>{d->qpos[qadr] - target_p[0], d->qpos[qadr + 1] - target_p[1],
                                                    d->qpos[qadr + 2] - target_p[2]};
      const long before = video.frames_written();
      video.on_step(m, d);
      progress.advance(static_cast<int>(video.frames_written() - before));
    }
    if (strobe) strobe->on_step(m, d);
  };
  record();
  for (long i = 0; i < steps; ++i) {
    if (a.path != "hover") {
      scripted_target(a.path, std::max(0.0, d->time + dt - t0), p_W, q_WB);
      set_hold_target(m, p_W, q_WB);
    }
    sim->step();
    record();
  }
  video.finish();
  if (strobe) strobe->finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("render-demo: %s: %ld frames %dx%d at %g fps (%s camera), %.1f s simulated in %.1f s wall; "
              "rendering %.1f frames/s\n",
              a.out.c_str(), video.frames_written(), a.width, a.height, a.fps, a.camera.c_str(), t0 + a.seconds, wall,
              video.render_seconds() > 0 ? video.frames_written() / video.render_seconds() : 0.0);
  if (strobe) std::printf("render-demo: %s: strobe of %d instants\n", a.strobe.c_str(), a.strobe_instants);
}

}  // namespace

void add_render_demo_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("render-demo", "Temporary: record Hong He held on the weld with its rotors at hover "
                                                "throttle to an H.264 MP4 (off-screen, OSMesa) and optionally a strobe PNG");
  auto a = std::make_shared<DemoArgs>();
  cmd->add_option("--out", a->out, "output video (.mp4)")->capture_default_str();
  cmd->add_option("--seconds", a->seconds, "recorded simulated time, s")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--camera", a->camera, "lab | side | chase (or any model camera name)")->capture_default_str();
  cmd->add_option("--width", a->width, "frame width, even")->capture_default_str();
  cmd->add_option("--height", a->height, "frame height, even")->capture_default_str();
  cmd->add_option("--fps", a->fps, "frames per simulated second")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--strobe", a->strobe, "also write a strobe still (.png) of the recorded interval");
  cmd->add_option("--strobe-instants", a->strobe_instants, "aircraft copies in the strobe")
      ->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--strobe-camera", a->strobe_camera, "overview (framed on the path) or a video camera name")
      ->capture_default_str();
  cmd->add_option("--path", a->path, "hover | figure8 (weld moved along the paper's 2 m x 1 m figure of eight)")
      ->capture_default_str();
  cmd->add_option("--preroll", a->preroll, "unrecorded rotor spin-up before frame 0, s")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  cmd->add_option("--throttle", a->throttle, "throttle of both rotors")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  cmd->add_option("--msaa", a->msaa, "multisampling (0 = off)")->check(CLI::Range(0, 16))->capture_default_str();
  cmd->add_flag("--no-shadows", a->no_shadows, "faster rendering without shadows");
  cmd->add_flag("--quiet", a->quiet, "no progress output");
  cmd->add_flag("--bench", a->bench, "only measure render frames/s at 640x480 and 1280x720 and exit");
  cmd->callback([a] {
    if (!a->bench) return run_demo(*a);
    for (const render::RenderBenchResult& r : render::bench_render_standard())
      std::printf("render-demo: bench %dx%d: %.1f frames/s (%d frames in %.2f s; %.1f ms CPU per frame; %s)\n",
                  r.width, r.height, r.fps, r.frames, r.seconds, r.cpu_ms_per_frame, r.gl_renderer.c_str());
  });
}

}  // namespace hongsim::cli
