#pragma once
// How the rotors read on video. A rotor at ~90 rev/s filmed at 30 frames/s turns ~3
// revolutions between frames: the blades alias (wagon-wheel effect) and at exactly 90 rev/s
// they even look parked. The renderer therefore
//  - draws the blades where they really are at the frame's instant (the blade bodies' pose in
//    mjData; no motion smear, no faked rotation), and
//  - adds a translucent disc over the swept area, with a thin ring on the tip path. The disc
//    is what a camera with a shutter open for a good part of the frame would record: the
//    time-average of the blades over several revolutions (blade solidity ~0.1 here, drawn
//    darker to stay visible on video). It casts no shadow.
// The overlay states the rotor speed in rev/s and rev/frame, so the viewer knows that the
// blade positions from frame to frame are samples, not motion.
#include <mujoco/mujoco.h>

#include <vector>

namespace hongsim::render {

struct RotorStyle {
  bool disc = true;                              // translucent swept disc
  float disc_rgba[4] = {0.10f, 0.10f, 0.12f, 0.30f};
  bool rim = true;                               // thin tip-path ring at the disc edge
  float rim_rgba[4] = {0.95f, 0.45f, 0.10f, 0.75f};
  bool blades = true;                            // model blade geoms at their true phase
  // A stopped rotor has no disc: the disc fades in from disc_min_speed to disc_full_speed
  // (rev/s). At 10 rev/s a 30 fps frame is a third of a revolution: a shutter-blurred blade.
  double disc_min_speed_rev_s = 1;
  double disc_full_speed_rev_s = 10;
};

// One swept disc, in world coordinates.
struct RotorDisc {
  float centre[3];
  float ex[3], ey[3];  // unit vectors spanning the disc plane (hub x, hub y)
  float radius;
  float visibility;    // 0..1, multiplies the alpha
};

class RotorDecoration {
 public:
  // Finds rotors named as in mjcf/rotor.xml (rotor{i}_hub, rotor{i}_blade{1,2}, rotor{i}_spin).
  // A model without rotors gets no decoration.
  explicit RotorDecoration(const mjModel* m, RotorStyle style = {});

  int n_rotors() const { return static_cast<int>(rotors_.size()); }
  double tip_radius(int rotor) const { return rotors_[rotor].tip_radius; }
  const RotorStyle& style() const { return style_; }

  // Shaft speeds in rev/s (positive in each rotor's nominal direction), read from d->qvel.
  std::vector<double> speeds_rev_s(const mjData* d) const;

  // True if scene geom `g` (from mjv_updateScene/mjv_addGeoms) is a model blade geom.
  bool is_blade_geom(const mjvGeom& g) const;

  // Drops the model blade geoms from the scene if style().blades is false.
  void apply_blade_style(mjvScene* scn) const;

  // Appends the discs of the rotors at the pose in d (xpos/xmat of the hubs, e.g. the
  // renderer's scratch data) to `out`. qvel (m->nv values) gives the rotor speeds for the
  // disc opacity; null: full opacity. Stopped rotors get no disc.
  void append_discs(const mjData* d, const double* qvel, std::vector<RotorDisc>& out) const;

 private:
  struct Rotor {
    int hub_body;
    int spin_dof;
    double tip_radius;  // hub axis to the farthest blade geom corner, m
  };
  std::vector<Rotor> rotors_;
  std::vector<char> blade_geom_;  // per model geom: belongs to a blade body
  RotorStyle style_;
};

// Draws the discs into the current OpenGL framebuffer right after mjr_render, with the
// camera matrices and depth buffer mjr_render left: translucent and unlit, depth-tested
// against the scene but not writing depth. They are drawn outside the mjvScene on purpose:
// MuJoCo 2.2.2 lets every scene geom except lines cast a shadow, and a swept disc must not
// throw the solid black shadow of a plate (the blades throw their own, at their true phase).
// segmentation: flat colour encoding segid + 1 (see OffscreenRenderer::draw).
void draw_rotor_discs(const std::vector<RotorDisc>& discs, const RotorStyle& style, bool segmentation,
                      int segid);

}  // namespace hongsim::render
