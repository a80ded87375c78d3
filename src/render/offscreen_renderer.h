#pragma once
// Renders a MuJoCo state off-screen (OSMesa + MuJoCo's mjr_* renderer) into an RgbImage.
//
// Rendering never touches the simulation's mjData: the renderer keeps its own scratch mjData,
// copies the pose into it (qpos, mocap pose and time: nq + 7 nmocap + 1 numbers) and runs
// forward kinematics there (mj_kinematics, mj_comPos, mj_camlight); it also reads the rotor
// speeds from qvel (disc opacity). mjv_updateScene, which takes a non-const mjData*, only
// ever sees the scratch copy. The physics stays bit-identical with and without rendering.
//
// Owns its OSMesa context; use one renderer on one thread.
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "render/image.h"
#include "render/osmesa_context.h"
#include "render/overlay.h"
#include "render/rotor_decoration.h"

namespace hongsim::render {

// llvmpipe (software) cost drivers. Every pass (scene, shadow map, shadowed scene,
// reflection) transforms every vertex, and MuJoCo draws a plane as a grid of quads at the
// MJCF plane's third size (the lab floor: 0.05 m -> 200 x 200 quads, more vertices than the
// rest of the scene together). The defaults keep shadows and 4x MSAA and:
//  - draw planes with a grid of at least 0.25 m (checked by eye: the lab's wide spotlight
//    lights the floor the same; ~2x faster),
//  - leave the planar reflection off (a second scene pass for a floor reflectance of 0.05),
//  - size the shadow map to the frame (1024^2 below 600 rows, 2048^2 above) instead of the
//    model's 4096^2: the lab spotlight's map spans ~6 m, so 1024 texels are ~6 mm, a
//    quarter of a blade's width.
struct RenderQuality {
  bool shadows = true;
  bool reflection = false;
  int msaa_samples = 4;         // off-screen multisampling (model: visual/quality/offsamples)
  int shadow_size = 0;          // shadow map side (model: visual/quality/shadowsize); 0 = auto
  double plane_grid_min = 0.25; // m, rendering grid of plane geoms at least this (0 = model's)
};

// Camera: a model camera by name ("lab", "side", ...), or
//  "chase":    a free camera aimed at a body's centre of mass (subtree) in every frame, at a
//              fixed distance, azimuth and elevation; the view does not roll, pitch or yaw
//              with the aircraft. Takes precedence over a model camera of that name
//              (hong_he.xml's trackcom "chase" camera is the same idea with a fixed offset).
//  "overview": a free camera at `lookat`, `distance`, `azimuth`, `elevation` (the strobe
//              frames the whole path with it).
// Azimuth 0 looks along world +x, 90 along +y; negative elevation looks down.
struct CameraSpec {
  std::string name = "lab";
  std::string track_body = "airframe";  // chase
  double distance = 2.6;                // m, chase and overview
  double azimuth_deg = 20;
  double elevation_deg = -22;
  double lookat[3] = {0, 0, 1};         // overview
};

struct RenderOptions {
  int width = 1280, height = 720;
  CameraSpec camera;
  RenderQuality quality;
  RotorStyle rotors;
  bool overlay = true;        // draw OverlayInfo text when given
  bool watermark = true;      // "hongsim simulation" in the bottom-right corner
  int max_geoms = 3000;       // scene capacity (strobe composites need more)
};

// A pose to render: the generalized positions and the time (what a strobe snapshot keeps).
struct Pose {
  const double* qpos = nullptr;       // m->nq values
  const double* qvel = nullptr;       // m->nv values, may be null (rotor disc opacity only)
  double time = 0;
  const double* mocap_pos = nullptr;  // m->nmocap * 3, may be null
  const double* mocap_quat = nullptr; // m->nmocap * 4, may be null
};
Pose pose_of(const mjData* d);

// The checks OffscreenRenderer's constructor makes before touching OpenGL (size, quality
// ranges, camera name): throws std::runtime_error with a one-line reason.
void check_render_options(const mjModel* m, const RenderOptions& options);

class OffscreenRenderer {
 public:
  // Validates the options (size, camera name) and creates the GL context and resources.
  // Throws std::runtime_error with a one-line reason.
  OffscreenRenderer(const mjModel* m, RenderOptions options);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  const RenderOptions& options() const { return options_; }
  const mjModel* model() const { return m_; }
  int width() const { return options_.width; }
  int height() const { return options_.height; }
  const char* gl_renderer() const { return gl_.renderer(); }
  const RotorDecoration& rotors() const { return rotors_; }

  // One frame of the state in d. Reads only d->qpos, d->qvel, d->mocap_*, d->time.
  const RgbImage& render(const mjData* d, const OverlayInfo* overlay = nullptr) {
    return render(pose_of(d), overlay);
  }
  const RgbImage& render(const Pose& pose, const OverlayInfo* overlay = nullptr);

  // --- Lower level, for composites (strobe) ---
  // Replaces the scene by the whole model at `pose` (static + dynamic geoms) and the rotor
  // discs by this pose's; sets the camera from this pose.
  void begin_scene(const Pose& pose);
  // Appends the dynamic (non-world-body) geoms and rotor discs at `pose` to the scene.
  // Throws if the scene is full (RenderOptions::max_geoms).
  void add_dynamic(const Pose& pose);
  mjvScene& scene() { return scn_; }
  // Rotor discs of the current scene (drawn after the scene, see rotor_decoration.h).
  std::vector<RotorDisc>& discs() { return discs_; }
  // Segmentation id the discs are drawn with: one past the scene's geoms.
  int disc_segid() const { return scn_.ngeom; }
  // Draws the current scene. segmentation: flat colours encoding scene geom index + 1 in
  // RGB (r + 256 g + 65536 b; 0 = background) instead of shading.
  const RgbImage& draw(const OverlayInfo* overlay = nullptr, bool segmentation = false);

  // Pixel coordinates (x right, y down, origin top-left, pixel centres at +0.5) of the world
  // point p_W in the current scene's camera; false if the point is behind the camera.
  bool project(const double p_W[3], double* x_px, double* y_px) const;

  // Switches to a free camera (the "overview" kind) for the following scenes.
  void set_free_camera(const double lookat[3], double distance, double azimuth_deg, double elevation_deg);
  // Vertical field of view of free and tracking cameras, degrees (model visual/global/fovy).
  double free_camera_fovy_deg() const { return m_->vis.global.fovy; }

  // The scratch mjData the renderer poses (read-only view, e.g. for hub positions).
  const mjData* scratch() const { return scratch_; }

 private:
  void set_pose(const Pose& pose);
  void setup_camera();

  const mjModel* m_;
  RenderOptions options_;
  OsmesaContext gl_;
  mjData* scratch_ = nullptr;
  mjvScene scn_;
  mjvOption opt_;
  mjvCamera cam_;
  int track_body_ = -1;  // chase camera
  mjrContext con_;
  RotorDecoration rotors_;
  std::vector<RotorDisc> discs_;
  RgbImage image_;
  std::vector<unsigned char> flipped_;
};

}  // namespace hongsim::render
