#include "render/render_bench.h"

#include <time.h>

#include <chrono>

#include "physics/rotor_geometry.h"
#include "sim/hold_weld.h"
#include "sim/model.h"

namespace hongsim::render {

RenderBenchResult bench_render(int width, int height, int frames, const RenderQuality& quality,
                               const std::string& camera) {
  ModelPtr model = load_model(bundled_model("hong_he.xml"));
  mjModel* m = model.get();
  DataPtr data(mj_makeData(m));
  mjData* d = data.get();
  const double p_W[3] = {0, 0, 1}, q_WB[4] = {0, 1, 0, 0};
  hold_airframe(m, d, p_W, q_WB);
  const std::vector<RotorRef> rotors = find_rotors(m);
  const double speed = 2 * mjPI * 90;  // rad/s, hover
  for (const RotorRef& r : rotors) d->qvel[r.spin_dof] = speed;

  RenderOptions o;
  o.width = width;
  o.height = height;
  o.quality = quality;
  o.camera.name = camera;
  OffscreenRenderer renderer(m, o);
  OverlayInfo overlay;
  overlay.experiment = "bench";
  overlay.actuation = "SEA";
  overlay.fps = 30;
  overlay.attitude_error_rad = std::array<double, 3>{0.01, -0.02, 0.03};
  overlay.position_error_m = std::array<double, 3>{0.01, 0.02, -0.01};

  auto advance = [&](int k) {  // rotors turn as at 30 frames/s; nothing else moves
    d->time = k / 30.0;
    for (const RotorRef& r : rotors) d->qpos[r.spin_qpos] += speed / 30.0;
    overlay.time_s = d->time;
    overlay.rotor_speed_rev_s = renderer.rotors().speeds_rev_s(d);
  };
  advance(0);
  renderer.render(d, &overlay);  // warm-up: shader compilation, texture upload
  auto cpu_seconds = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  };
  const double cpu_start = cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  for (int k = 1; k <= frames; ++k) {
    advance(k);
    renderer.render(d, &overlay);
  }
  RenderBenchResult r;
  r.width = width;
  r.height = height;
  r.frames = frames;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.fps = frames / r.seconds;
  r.cpu_ms_per_frame = 1e3 * (cpu_seconds() - cpu_start) / frames;
  r.gl_renderer = renderer.gl_renderer();
  return r;
}

std::vector<RenderBenchResult> bench_render_standard(int frames) {
  return {bench_render(640, 480, frames), bench_render(1280, 720, frames)};
}

}  // namespace hongsim::render
