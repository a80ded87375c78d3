#include "render/scenario_video.h"

#include <cmath>

#include "fsw/flight_software.h"
#include "fsw/frames.h"
#include "render/strobe.h"
#include "render/video_recorder.h"
#include "sim/model.h"
#include "sim/simulation.h"

namespace hongsim::render {
namespace {

RenderOptions render_options(const ScenarioVideoOptions& o) {
  RenderOptions r;
  r.width = o.width;
  r.height = o.height;
  r.camera.name = o.camera;
  return r;
}

}  // namespace

ScenarioVideo::ScenarioVideo(const Scenario& scenario, ScenarioVideoOptions options)
    : scenario_(scenario), options_(std::move(options)) {
  const ModelPtr m = load_model(scenario.model);
  if (!options_.video.empty()) {
    VideoOptions v;
    v.out = options_.video;
    v.duration = scenario.duration_s;
    v.fps = options_.fps;
    v.render = render_options(options_);
    VideoRecorder::preflight(m.get(), v);
  }
  if (!options_.strobe.empty()) {
    StrobeOptions s;
    s.out = options_.strobe;
    StrobeRecorder::preflight(m.get(), s);
  }
}

ScenarioVideo::~ScenarioVideo() = default;

RunObserver ScenarioVideo::observer() {
  return [this](const Simulation& sim, const FlightSoftware& fsw, double ft, bool last) { on_step(sim, fsw, ft, last); };
}

void ScenarioVideo::on_step(const Simulation& sim, const FlightSoftware& fsw, double ft, bool last_step) {
  if (ft < -1e-12) return;
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  if (!options_.video.empty() && !video_) {
    VideoOptions v;
    v.out = options_.video;
    v.duration = scenario_.duration_s;
    v.t0 = d->time - ft;
    v.fps = options_.fps;
    v.render = render_options(options_);
    video_ = std::make_unique<VideoRecorder>(m, v);
    OverlayInfo& info = video_->overlay();
    info.experiment = scenario_.experiment;
    info.actuation = scenario_.actuation == "sea" ? "SEA" : scenario_.actuation == "cea" ? "CEA" : scenario_.actuation;
  }
  if (!options_.strobe.empty() && !strobe_) {
    StrobeOptions s;
    s.out = options_.strobe;
    s.instants = options_.strobe_instants;
    s.t_start = d->time - ft;
    // The last instant a little before the end, so that the final physics step (which may
    // land a rounding error short of it) still captures it.
    s.t_end = s.t_start + 0.98 * scenario_.duration_s;
    strobe_ = std::make_unique<StrobeRecorder>(m, s);
  }
  if (video_) {  // numbers only: the strings were set once
    OverlayInfo& info = video_->overlay();
    info.time_s = ft;
    const int body = mj_name2id(m, mjOBJ_BODY, "airframe");
    const Eigen::Vector3d rpy = frames::euler_rpy(frames::q_NB_from_world(d->xquat + 4 * body));
    const FswTelemetry& tm = fsw.telemetry();
    info.attitude_error_rad = std::array<double, 3>{std::remainder(rpy.x() - tm.sp_roll, 2 * M_PI),
                                                    std::remainder(rpy.y() - tm.sp_pitch, 2 * M_PI),
                                                    std::remainder(rpy.z() - tm.sp_yaw, 2 * M_PI)};
    const Eigen::Vector3d sp_W = frames::world_from_ned(tm.sp_p_N);
    info.position_error_m = std::array<double, 3>{d->xpos[3 * body] - sp_W.x(), d->xpos[3 * body + 1] - sp_W.y(),
                                                  d->xpos[3 * body + 2] - sp_W.z()};
  }
  if (video_) video_->on_step(m, d);
  if (strobe_) strobe_->on_step(m, d);
  // Finish on the last step, while the simulation's mjModel (which the recorders keep a
  // pointer to) is still alive.
  if (last_step) finish(ft < scenario_.duration_s - 0.5 * m->opt.timestep);
}

void ScenarioVideo::finish(bool flight_ended_early) {
  if (finished_) return;
  finished_ = true;
  if (video_) video_->finish(flight_ended_early);
  if (strobe_) strobe_->finish(flight_ended_early);
  video_.reset();
  strobe_.reset();
}

}  // namespace hongsim::render
