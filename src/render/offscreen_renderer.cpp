#include "render/offscreen_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

namespace hongsim::render {
namespace {

constexpr int kMinSize = 16, kMaxSize = 8192;

std::string camera_names(const mjModel* m) {
  std::string names = "chase, overview";
  for (int i = 0; i < m->ncam; ++i) {
    const char* n = mj_id2name(m, mjOBJ_CAMERA, i);
    if (n && std::strcmp(n, "chase") != 0) names += std::string(", ") + n;
  }
  return names;
}

RenderOptions validated(const mjModel* m, RenderOptions o) {
  if (o.width < kMinSize || o.width > kMaxSize || o.height < kMinSize || o.height > kMaxSize) {
    throw std::runtime_error("render: size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                             " out of range (" + std::to_string(kMinSize) + ".." + std::to_string(kMaxSize) + ")");
  }
  if (o.quality.msaa_samples < 0 || o.quality.msaa_samples > 16)
    throw std::runtime_error("render: msaa_samples must be 0..16");
  if (o.quality.shadow_size < 0 || o.quality.shadow_size > 8192)
    throw std::runtime_error("render: shadow_size must be 0..8192");
  if (o.camera.name == "chase") {
    if (mj_name2id(m, mjOBJ_BODY, o.camera.track_body.c_str()) < 0)
      throw std::runtime_error("render: camera chase: the model has no body '" + o.camera.track_body + "' to follow");
  } else if (o.camera.name == "overview") {
    if (!(o.camera.distance > 0)) throw std::runtime_error("render: camera overview: distance must be > 0");
  } else if (mj_name2id(m, mjOBJ_CAMERA, o.camera.name.c_str()) < 0) {
    throw std::runtime_error("render: unknown camera '" + o.camera.name + "' (available: " + camera_names(m) + ")");
  }
  if (o.max_geoms < 100) o.max_geoms = 100;
  return o;
}

std::mutex& make_context_mutex() {
  static std::mutex mutex;
  return mutex;
}

int font_scale_for(int height) {
  if (height >= 1000) return mjFONTSCALE_200;
  if (height >= 700) return mjFONTSCALE_150;
  return mjFONTSCALE_100;
}

}  // namespace

void check_render_options(const mjModel* m, const RenderOptions& options) { validated(m, options); }

Pose pose_of(const mjData* d) { return Pose{d->qpos, d->qvel, d->time, d->mocap_pos, d->mocap_quat}; }

OffscreenRenderer::OffscreenRenderer(const mjModel* m, RenderOptions options)
    : m_(m), options_(validated(m, std::move(options))), rotors_(m, options_.rotors) {
  gl_.make_current();
  scratch_ = mj_makeData(m_);
  if (!scratch_) throw std::runtime_error("render: cannot allocate mjData");
  mjv_defaultScene(&scn_);
  mjv_makeScene(m_, &scn_, options_.max_geoms);
  mjv_defaultOption(&opt_);
  mjv_defaultCamera(&cam_);
  setup_camera();

  // mjr_makeContext sizes the off-screen buffer, MSAA and shadow map from m->vis and builds
  // the plane grids from m->geom_size. The renderer takes the model const, so it passes a
  // shallow copy of the mjModel struct with those settings changed (geom_size pointing at a
  // local copy); every other array pointer still refers to the caller's model, and
  // mjr_makeContext only reads through them (textures, meshes, height fields).
  mjModel tweaked = *m_;
  tweaked.vis.global.offwidth = options_.width;
  tweaked.vis.global.offheight = options_.height;
  tweaked.vis.quality.offsamples = options_.quality.msaa_samples;
  tweaked.vis.quality.shadowsize =
      options_.quality.shadow_size > 0 ? options_.quality.shadow_size : (options_.height < 600 ? 1024 : 2048);
  std::vector<mjtNum> geom_size(m_->geom_size, m_->geom_size + 3 * m_->ngeom);  // only for makeContext
  for (int g = 0; g < m_->ngeom; ++g)
    if (m_->geom_type[g] == mjGEOM_PLANE)
      geom_size[3 * g + 2] = std::max<mjtNum>(geom_size[3 * g + 2], options_.quality.plane_grid_min);
  tweaked.geom_size = geom_size.data();
  mjr_defaultContext(&con_);
  {
    // mjr_makeContext (re)loads MuJoCo's process-wide OpenGL function pointers: one at a
    // time when renderers are built on several threads (one context per thread).
    std::lock_guard<std::mutex> lock(make_context_mutex());
    mjr_makeContext(&tweaked, &con_, font_scale_for(options_.height));
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&con_);
    mjv_freeScene(&scn_);
    mj_deleteData(scratch_);
    throw std::runtime_error("render: the OpenGL context has no off-screen framebuffer");
  }
  image_ = RgbImage(options_.width, options_.height);
  flipped_.resize(image_.pixels.size());
}

OffscreenRenderer::~OffscreenRenderer() {
  gl_.make_current();
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
  mj_deleteData(scratch_);
}

void OffscreenRenderer::setup_camera() {
  const CameraSpec& c = options_.camera;
  if (c.name == "chase") {
    // A free camera whose lookat is set to the body's subtree centre of mass at every
    // scene (begin_scene). Not mjCAMERA_TRACKING: MuJoCo filters its lookat over successive
    // updates, which would make a frame depend on which frames were rendered before it.
    track_body_ = mj_name2id(m_, mjOBJ_BODY, c.track_body.c_str());
    const double origin[3] = {0, 0, 0};
    set_free_camera(origin, c.distance, c.azimuth_deg, c.elevation_deg);
  } else if (c.name == "overview") {
    set_free_camera(c.lookat, c.distance, c.azimuth_deg, c.elevation_deg);
  } else {
    cam_.type = mjCAMERA_FIXED;
    cam_.fixedcamid = mj_name2id(m_, mjOBJ_CAMERA, c.name.c_str());
  }
}

void OffscreenRenderer::set_free_camera(const double lookat[3], double distance, double azimuth_deg,
                                        double elevation_deg) {
  cam_.type = mjCAMERA_FREE;
  mju_copy3(cam_.lookat, lookat);
  cam_.distance = distance;
  cam_.azimuth = azimuth_deg;
  cam_.elevation = elevation_deg;
}

void OffscreenRenderer::set_pose(const Pose& pose) {
  mju_copy(scratch_->qpos, pose.qpos, m_->nq);
  if (m_->nmocap > 0) {
    if (pose.mocap_pos) mju_copy(scratch_->mocap_pos, pose.mocap_pos, 3 * m_->nmocap);
    if (pose.mocap_quat) mju_copy(scratch_->mocap_quat, pose.mocap_quat, 4 * m_->nmocap);
  }
  scratch_->time = pose.time;
  mj_kinematics(m_, scratch_);
  mj_comPos(m_, scratch_);   // subtree centres of mass: tracking and trackcom cameras
  mj_camlight(m_, scratch_); // camera and light poses
}

void OffscreenRenderer::begin_scene(const Pose& pose) {
  set_pose(pose);
  if (track_body_ >= 0) mju_copy3(cam_.lookat, scratch_->subtree_com + 3 * track_body_);
  mjv_updateScene(m_, scratch_, &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  rotors_.apply_blade_style(&scn_);
  discs_.clear();
  rotors_.append_discs(scratch_, pose.qvel, discs_);
}

void OffscreenRenderer::add_dynamic(const Pose& pose) {
  // A full scene would be a MuJoCo warning (mjWARN_VGEOMFULL) and missing geoms.
  if (scn_.ngeom + m_->ngeom > scn_.maxgeom)
    throw std::runtime_error("render: scene full (" + std::to_string(scn_.maxgeom) + " geoms); raise max_geoms");
  set_pose(pose);
  mjv_addGeoms(m_, scratch_, &opt_, nullptr, mjCAT_DYNAMIC, &scn_);
  rotors_.apply_blade_style(&scn_);
  rotors_.append_discs(scratch_, pose.qvel, discs_);
}

const RgbImage& OffscreenRenderer::render(const Pose& pose, const OverlayInfo* overlay) {
  begin_scene(pose);
  return draw(overlay, false);
}

const RgbImage& OffscreenRenderer::draw(const OverlayInfo* overlay, bool segmentation) {
  gl_.make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  scn_.flags[mjRND_SHADOW] = options_.quality.shadows && !segmentation;
  scn_.flags[mjRND_REFLECTION] = options_.quality.reflection && !segmentation;
  scn_.flags[mjRND_SEGMENT] = segmentation;
  scn_.flags[mjRND_IDCOLOR] = segmentation;
  const mjrRect viewport{0, 0, options_.width, options_.height};
  mjr_render(viewport, &scn_, &con_);
  draw_rotor_discs(discs_, options_.rotors, segmentation, disc_segid());
  if (!segmentation) {
    if (overlay && options_.overlay) {
      const OverlayColumns text = format_overlay(*overlay);
      if (!text.labels.empty())
        mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.labels.c_str(), text.values.c_str(), &con_);
    }
    if (options_.watermark)
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, viewport, "hongsim simulation", "MuJoCo 2.2.2", &con_);
  }
  scn_.flags[mjRND_SEGMENT] = 0;
  scn_.flags[mjRND_IDCOLOR] = 0;
  mjr_readPixels(flipped_.data(), nullptr, viewport, &con_);
  // OpenGL rows run bottom to top.
  const std::size_t row = 3 * static_cast<std::size_t>(options_.width);
  for (int y = 0; y < options_.height; ++y)
    std::memcpy(image_.pixels.data() + row * y, flipped_.data() + row * (options_.height - 1 - y), row);
  return image_;
}

bool OffscreenRenderer::project(const double p_W[3], double* x_px, double* y_px) const {
  const mjvGLCamera cam = mjv_averageCamera(scn_.camera, scn_.camera + 1);
  double forward[3], up[3], right[3], rel[3];
  for (int i = 0; i < 3; ++i) {
    forward[i] = cam.forward[i];
    up[i] = cam.up[i];
    rel[i] = p_W[i] - cam.pos[i];
  }
  mju_cross(right, forward, up);
  const double z = mju_dot3(rel, forward);
  if (z <= 0) return false;
  // mjr_render's projection: glFrustum(center -+ halfwidth, bottom, top, near, far) with
  // halfwidth = 0.5 * aspect * (top - bottom), all at the near plane.
  const double aspect = double(options_.width) / options_.height;
  const double halfwidth = 0.5 * aspect * (cam.frustum_top - cam.frustum_bottom);
  const double xn = mju_dot3(rel, right) * cam.frustum_near / z;
  const double yn = mju_dot3(rel, up) * cam.frustum_near / z;
  const double ndc_x = (xn - cam.frustum_center) / halfwidth;
  const double ndc_y = (yn - 0.5 * (cam.frustum_top + cam.frustum_bottom)) / (0.5 * (cam.frustum_top - cam.frustum_bottom));
  *x_px = 0.5 * (ndc_x + 1) * options_.width;
  *y_px = 0.5 * (1 - ndc_y) * options_.height;
  return true;
}

}  // namespace hongsim::render
