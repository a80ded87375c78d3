#include "render/strobe.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "render/output_path.h"
#include "render/png_file.h"

namespace hongsim::render {
namespace {

constexpr int kMaxPathPoints = 600;
constexpr double kPathWidth = 0.006;  // m

StrobeOptions validated(const mjModel* m, StrobeOptions o) {
  check_output_path(o.out, "strobe");
  if (o.instants < 1) throw std::runtime_error("strobe: instants must be >= 1");
  if (!(o.t_end >= o.t_start)) throw std::runtime_error("strobe: t_end must be >= t_start");
  if (!(o.fade >= 0 && o.fade <= 1)) throw std::runtime_error("strobe: fade must be in 0..1");
  if (mj_name2id(m, mjOBJ_BODY, o.path_body.c_str()) < 0)
    throw std::runtime_error("strobe: the model has no body '" + o.path_body + "'");
  o.render.overlay = false;
  // Scene capacity: the model once, the moving geoms and rotor decorations at every other
  // instant, the path, some margin. A full scene would be a MuJoCo warning.
  const int per_instant = m->ngeom;
  o.render.max_geoms = std::max(o.render.max_geoms, m->ngeom + o.instants * per_instant + kMaxPathPoints + 200);
  return o;
}

}  // namespace

void StrobeRecorder::preflight(const mjModel* m, const StrobeOptions& options) {
  check_render_options(m, validated(m, options).render);
}

StrobeRecorder::StrobeRecorder(const mjModel* m, StrobeOptions options)
    : m_(m), options_(validated(m, std::move(options))), tolerance_(0.5 * m->opt.timestep) {
  renderer_ = std::make_unique<OffscreenRenderer>(m_, options_.render);
  const auto n = static_cast<std::size_t>(options_.instants);
  qpos_.resize(n * static_cast<std::size_t>(m_->nq));
  qvel_.resize(n * static_cast<std::size_t>(m_->nv));
  time_.resize(n);
  path_body_ = mj_name2id(m_, mjOBJ_BODY, options_.path_body.c_str());
  path_interval_ = (options_.t_end - options_.t_start) / (kMaxPathPoints - 1);
  next_path_time_ = options_.t_start;
  path_.reserve(kMaxPathPoints + 1);
}

StrobeRecorder::~StrobeRecorder() = default;

double StrobeRecorder::instant_time(int j) const {
  if (options_.instants == 1) return options_.t_start;
  return options_.t_start + j * (options_.t_end - options_.t_start) / (options_.instants - 1);
}

void StrobeRecorder::on_step(const mjModel* m, const mjData* d) {
  if (m != m_) throw std::logic_error("strobe: on_step with a different mjModel than the recorder was built for");
  while (captured_ < time_.size() && d->time >= instant_time(static_cast<int>(captured_)) - tolerance_) {
    mju_copy(qpos_.data() + captured_ * m_->nq, d->qpos, m_->nq);
    mju_copy(qvel_.data() + captured_ * m_->nv, d->qvel, m_->nv);
    time_[captured_] = d->time;
    ++captured_;
  }
  if (options_.path && path_.size() < kMaxPathPoints && d->time >= next_path_time_ - tolerance_ &&
      d->time <= options_.t_end + tolerance_) {
    // xpos after mj_step1 of this step: the pose at the start of the step (plenty for a line).
    const double* p = d->xpos + 3 * path_body_;
    path_.push_back({p[0], p[1], p[2]});
    next_path_time_ += path_interval_ > 0 ? path_interval_ : 1e300;
  }
}

void StrobeRecorder::frame_overview(double lookat[3], double* distance) const {
  const int qadr = m_->jnt_qposadr[m_->body_jntadr[path_body_]];
  const bool free_root = m_->body_jntnum[path_body_] > 0 && m_->jnt_type[m_->body_jntadr[path_body_]] == mjJNT_FREE;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  auto include = [&](const double* p) {
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  };
  for (std::size_t j = 0; j < captured_ && free_root; ++j) include(qpos_.data() + j * m_->nq + qadr);
  for (const auto& p : path_) include(p.data());
  if (lo[0] > hi[0]) {  // nothing known: the model's centre
    for (int i = 0; i < 3; ++i) lo[i] = hi[i] = m_->stat.center[i];
  }
  double half_diagonal = 0;
  for (int i = 0; i < 3; ++i) {
    lookat[i] = 0.5 * (lo[i] + hi[i]);
    half_diagonal += 0.25 * (hi[i] - lo[i]) * (hi[i] - lo[i]);
  }
  // Margin: about the aircraft's half span around the path of its centre.
  const double radius = std::sqrt(half_diagonal) + 0.6;
  const double half_fov = 0.5 * renderer_->free_camera_fovy_deg() * mjPI / 180.0;
  *distance = std::max(1.5, radius / std::tan(half_fov));
}

RgbImage StrobeRecorder::compose() {
  if (captured_ == 0) throw std::runtime_error("strobe: no instant captured yet");
  if (options_.render.camera.name == "overview") {
    double lookat[3], distance;
    frame_overview(lookat, &distance);
    renderer_->set_free_camera(lookat, distance, options_.render.camera.azimuth_deg,
                               options_.render.camera.elevation_deg);
  }
  auto pose = [&](std::size_t j) {
    return Pose{qpos_.data() + j * m_->nq, qvel_.data() + j * m_->nv, time_[j], nullptr, nullptr};
  };
  OffscreenRenderer& r = *renderer_;
  mjvScene& scn = r.scene();
  // Foreground = geoms of the aircraft (bodies under the path body's root), decorations
  // (rotor discs, the path) - keyed by segmentation id.
  const int root = m_->body_rootid[path_body_];
  std::vector<char> foreground;
  auto mark = [&](int from) {
    for (int i = from; i < scn.ngeom; ++i) {
      const mjvGeom& g = scn.geoms[i];
      bool fg = g.category == mjCAT_DECOR;
      if (g.objtype == mjOBJ_GEOM && g.objid >= 0) fg = m_->body_rootid[m_->geom_bodyid[g.objid]] == root;
      if (g.segid < 0) continue;
      if (static_cast<std::size_t>(g.segid) >= foreground.size()) foreground.resize(static_cast<std::size_t>(g.segid) + 1, 0);
      foreground[static_cast<std::size_t>(g.segid)] = fg;
    }
  };
  r.begin_scene(pose(captured_ - 1));
  mark(0);
  for (std::size_t j = 0; j + 1 < captured_; ++j) {
    const int before = scn.ngeom;
    r.add_dynamic(pose(j));
    mark(before);
  }
  if (options_.path && path_.size() >= 2) {
    const int before = scn.ngeom;
    for (std::size_t i = 1; i < path_.size() && scn.ngeom < scn.maxgeom; ++i) {
      mjvGeom* g = scn.geoms + scn.ngeom;
      mjv_initGeom(g, mjGEOM_CAPSULE, nullptr, nullptr, nullptr, options_.path_rgba);
      mjv_makeConnector(g, mjGEOM_CAPSULE, kPathWidth, path_[i - 1][0], path_[i - 1][1], path_[i - 1][2],
                        path_[i][0], path_[i][1], path_[i][2]);
      g->category = mjCAT_DECOR;
      g->objtype = mjOBJ_UNKNOWN;
      g->objid = -1;
      g->segid = scn.ngeom;
      ++scn.ngeom;
    }
    mark(before);
  }
  RgbImage shaded = r.draw(nullptr, false);
  const RgbImage& ids = r.draw(nullptr, true);  // not multisampled: exact ids
  const int w = shaded.width, h = shaded.height;
  std::vector<char> keep(static_cast<std::size_t>(w) * h, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const unsigned char* s = ids.at(x, y);
      const long id = long(s[0]) + 256L * s[1] + 65536L * s[2] - 1;  // segid, -1 = background
      keep[static_cast<std::size_t>(y) * w + x] =
          id == r.disc_segid() ||
          (id >= 0 && static_cast<std::size_t>(id) < foreground.size() && foreground[static_cast<std::size_t>(id)]);
    }
  }
  // Grow the mask by one pixel: the shaded image is antialiased, its aircraft edges reach
  // one pixel beyond the segmentation's hard edges.
  const double f = options_.fade;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      bool fg = false;
      for (int dy = -1; dy <= 1 && !fg; ++dy)
        for (int dx = -1; dx <= 1 && !fg; ++dx) {
          const int xx = x + dx, yy = y + dy;
          fg = xx >= 0 && yy >= 0 && xx < w && yy < h && keep[static_cast<std::size_t>(yy) * w + xx];
        }
      if (fg) continue;
      unsigned char* p = shaded.at(x, y);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<unsigned char>(std::lround(p[c] * (1 - f) + 255 * f));
    }
  }
  return shaded;
}

void StrobeRecorder::finish(bool flight_ended_early) {
  if (captured_ < time_.size() && !(flight_ended_early && captured_ > 0)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "the simulation stopped before instant %zu of %zu (t = %.4f s); no still written",
                  captured_ + 1, time_.size(), instant_time(static_cast<int>(captured_)));
    throw std::runtime_error("strobe: " + options_.out.string() + ": " + buf);
  }
  write_png(options_.out, compose());
}

}  // namespace hongsim::render
