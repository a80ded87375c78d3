#include "render/rotor_decoration.h"

#include <algorithm>
#include <cmath>

#include "physics/rotor_geometry.h"

#if HONGSIM_HAVE_OSMESA
#include <GL/gl.h>
#endif

namespace hongsim::render {
namespace {

constexpr int kDiscSegments = 72;
constexpr float kRimWidth = 0.004f;  // m

// Radial distance from the hub axis of the farthest point of geom g (box corners exactly,
// other types by their bounding sphere), for a blade body at its rest pose in the hub frame.
double geom_radial_extent(const mjModel* m, int g, const double p_HB[3], const double R_HB[9]) {
  double p_BG[3], R_BG[9];
  mju_copy3(p_BG, m->geom_pos + 3 * g);
  mju_quat2Mat(R_BG, m->geom_quat + 4 * g);
  const double* s = m->geom_size + 3 * g;
  double extent = 0;
  if (m->geom_type[g] == mjGEOM_BOX) {
    for (int c = 0; c < 8; ++c) {
      const double corner_G[3] = {(c & 1 ? 1 : -1) * s[0], (c & 2 ? 1 : -1) * s[1], (c & 4 ? 1 : -1) * s[2]};
      double corner_B[3], corner_H[3];
      mju_rotVecMat(corner_B, corner_G, R_BG);
      mju_addTo3(corner_B, p_BG);
      mju_rotVecMat(corner_H, corner_B, R_HB);
      mju_addTo3(corner_H, p_HB);
      extent = std::max(extent, std::hypot(corner_H[0], corner_H[1]));
    }
  } else {
    double centre_H[3];
    mju_rotVecMat(centre_H, p_BG, R_HB);
    mju_addTo3(centre_H, p_HB);
    extent = std::hypot(centre_H[0], centre_H[1]) + m->geom_rbound[g];
  }
  return extent;
}

}  // namespace

RotorDecoration::RotorDecoration(const mjModel* m, RotorStyle style) : style_(style) {
  blade_geom_.assign(static_cast<std::size_t>(m->ngeom), 0);
  for (const RotorRef& r : find_rotors(m)) {
    Rotor rotor{};
    rotor.hub_body = r.hub_body;
    rotor.spin_dof = r.spin_dof;
    for (const BladeRef& blade : r.blades) {
      double R_HB[9];
      mju_quat2Mat(R_HB, m->body_quat + 4 * blade.body);
      const double* p_HB = m->body_pos + 3 * blade.body;
      for (int g = m->body_geomadr[blade.body]; g < m->body_geomadr[blade.body] + m->body_geomnum[blade.body]; ++g) {
        blade_geom_[static_cast<std::size_t>(g)] = 1;
        rotor.tip_radius = std::max(rotor.tip_radius, geom_radial_extent(m, g, p_HB, R_HB));
      }
    }
    rotors_.push_back(rotor);
  }
}

std::vector<double> RotorDecoration::speeds_rev_s(const mjData* d) const {
  std::vector<double> speeds;
  speeds.reserve(rotors_.size());
  for (const Rotor& r : rotors_) speeds.push_back(d->qvel[r.spin_dof] / (2 * mjPI));
  return speeds;
}

bool RotorDecoration::is_blade_geom(const mjvGeom& g) const {
  return g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < static_cast<int>(blade_geom_.size()) &&
         blade_geom_[static_cast<std::size_t>(g.objid)];
}

void RotorDecoration::apply_blade_style(mjvScene* scn) const {
  if (style_.blades) return;
  int kept = 0;
  for (int i = 0; i < scn->ngeom; ++i) {
    if (is_blade_geom(scn->geoms[i])) continue;
    if (kept != i) scn->geoms[kept] = scn->geoms[i];
    scn->geoms[kept].segid = kept;
    ++kept;
  }
  scn->ngeom = kept;
}

void RotorDecoration::append_discs(const mjData* d, const double* qvel, std::vector<RotorDisc>& out) const {
  if (!style_.disc && !style_.rim) return;
  for (const Rotor& r : rotors_) {
    double visibility = 1;
    if (qvel) {
      const double speed = std::fabs(qvel[r.spin_dof]) / (2 * mjPI);
      const double span = std::max(1e-9, style_.disc_full_speed_rev_s - style_.disc_min_speed_rev_s);
      visibility = std::clamp((speed - style_.disc_min_speed_rev_s) / span, 0.0, 1.0);
    }
    if (visibility <= 0) continue;
    const double* p = d->xpos + 3 * r.hub_body;
    const double* R = d->xmat + 9 * r.hub_body;  // columns: hub x, y, z (z = shaft)
    RotorDisc disc{};
    for (int i = 0; i < 3; ++i) {
      disc.centre[i] = static_cast<float>(p[i]);
      disc.ex[i] = static_cast<float>(R[3 * i]);
      disc.ey[i] = static_cast<float>(R[3 * i + 1]);
    }
    disc.radius = static_cast<float>(r.tip_radius);
    disc.visibility = static_cast<float>(visibility);
    out.push_back(disc);
  }
}

#if HONGSIM_HAVE_OSMESA

namespace {

void disc_point(const RotorDisc& d, float radius, int k, float out[3]) {
  const float a = 2.0f * static_cast<float>(mjPI) * static_cast<float>(k) / kDiscSegments;
  const float c = std::cos(a), s = std::sin(a);
  for (int i = 0; i < 3; ++i) out[i] = d.centre[i] + radius * (c * d.ex[i] + s * d.ey[i]);
}

}  // namespace

void draw_rotor_discs(const std::vector<RotorDisc>& discs, const RotorStyle& style, bool segmentation, int segid) {
  if (discs.empty()) return;
  glPushAttrib(GL_ENABLE_BIT | GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_CURRENT_BIT);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glDisable(GL_FOG);
  glActiveTexture(GL_TEXTURE1);
  glDisable(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_TEXTURE_CUBE_MAP);
  glEnable(GL_DEPTH_TEST);  // depth function and matrices: as mjr_render left them
  if (segmentation) {
    glDisable(GL_BLEND);
    const unsigned id = static_cast<unsigned>(segid + 1);
    glColor4ub(id & 0xFF, (id >> 8) & 0xFF, (id >> 16) & 0xFF, 0xFF);
  } else {
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
  }
  float q[3];
  for (const RotorDisc& d : discs) {
    if (style.disc) {
      if (!segmentation)
        glColor4f(style.disc_rgba[0], style.disc_rgba[1], style.disc_rgba[2], style.disc_rgba[3] * d.visibility);
      glBegin(GL_TRIANGLE_FAN);
      glVertex3fv(d.centre);
      for (int k = 0; k <= kDiscSegments; ++k) {
        disc_point(d, d.radius, k, q);
        glVertex3fv(q);
      }
      glEnd();
    }
    if (style.rim) {
      if (!segmentation)
        glColor4f(style.rim_rgba[0], style.rim_rgba[1], style.rim_rgba[2], style.rim_rgba[3] * d.visibility);
      glBegin(GL_TRIANGLE_STRIP);
      for (int k = 0; k <= kDiscSegments; ++k) {
        disc_point(d, d.radius, k, q);
        glVertex3fv(q);
        disc_point(d, d.radius - kRimWidth, k, q);
        glVertex3fv(q);
      }
      glEnd();
    }
  }
  glPopAttrib();
}

#else

void draw_rotor_discs(const std::vector<RotorDisc>&, const RotorStyle&, bool, int) {}

#endif

}  // namespace hongsim::render
