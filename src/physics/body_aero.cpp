#include "physics/body_aero.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/held_update.h"
#include "physics/rotor_geometry.h"
#include "physics/rotor_slipstreams.h"
#include "sim/model.h"
#include "sim/params.h"

namespace hongsim {
namespace {

// Columns of a geom's rotation in its body frame: its axes.
void geom_axes_B(const mjModel* m, int g, double axes[3][3]) {
  double R[9];
  mju_quat2Mat(R, m->geom_quat + 4 * g);
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) axes[k][i] = R[3 * i + k];
}

// Width of the section seen by a cross flow along unit e (e perpendicular to the axis).
double projected_width(const CrossFlowSegment& s, const double e1[3], const double e2[3], const double e[3]) {
  if (s.round) return 2 * s.half_width[0];
  return 2 * (s.half_width[0] * std::fabs(mju_dot3(e, e2)) + s.half_width[1] * std::fabs(mju_dot3(e, e1)));
}

// Cut [s0, s1] along `axis` through `centre` into segments no longer than `max_len`.
void add_segments(std::vector<CrossFlowSegment>& out, const CrossFlowSegment& proto, const double centre[3],
                  double s_centre, double s0, double s1, double max_len) {
  const int n = std::max(1, static_cast<int>(std::ceil((s1 - s0) / max_len - 1e-9)));
  const double span_width =
      proto.round ? 2 * proto.half_width[0]
                  : 2 * (proto.half_width[0] * std::fabs(proto.e1_B[1]) + proto.half_width[1] * std::fabs(proto.e2_B[1]));
  const double len = (s1 - s0) / n;
  for (int k = 0; k < n; ++k) {
    CrossFlowSegment s = proto;
    const double sm = s0 + (k + 0.5) * len - s_centre;
    for (int i = 0; i < 3; ++i) s.p_B[i] = centre[i] + sm * s.axis_B[i];
    s.length_m = len;
    s.span_width = span_width;
    if (k > 0) {  // the section's growth and the nose face belong to its first segment
      s.added_area_growth[0] = s.added_area_growth[1] = 0;
      s.nose_area = 0;
    }
    out.push_back(s);
  }
}

int airframe_geom(const mjModel* m, const std::string& name, int airframe_body, const char* list) {
  const int g = require_id(m, mjOBJ_GEOM, name);
  if (m->geom_bodyid[g] != airframe_body)
    throw std::runtime_error(std::string("body_aero: geom '") + name + "' in " + list +
                             " must belong to body 'airframe'");
  return g;
}

// A box geom seen along `axis`: its half length along it and its section, (e1, e2, axis)
// right-handed; throws unless one of its axes is the axis.
struct BoxSection {
  double half_axial = 0;
  double e1[3], e2[3], half_width[2];
};

BoxSection box_section(const mjModel* m, int g, const double axis[3]) {
  double ax[3][3];
  geom_axes_B(m, g, ax);
  BoxSection b;
  int k_axis = -1, k1 = -1;
  bool skewed = false;
  for (int k = 0; k < 3; ++k) {
    const double c = std::fabs(mju_dot3(ax[k], axis));
    if (c > 1 - 1e-6) k_axis = k;
    else if (c > 1e-6) skewed = true;
    else if (k1 < 0) k1 = k;
  }
  if (k_axis < 0 || skewed)
    throw std::runtime_error("body_aero: pod geom '" + std::string(m->names + m->name_geomadr[g]) +
                             "' is not aligned with the pod's axis");
  b.half_axial = m->geom_size[3 * g + k_axis];
  for (int i = 0; i < 3; ++i) b.e1[i] = ax[k1][i];
  mju_cross(b.e2, axis, b.e1);
  b.half_width[0] = m->geom_size[3 * g + k1];
  b.half_width[1] = m->geom_size[3 * g + (3 - k_axis - k1)];
  return b;
}

// The pod: boxes in a row along the first one's longest axis, nose first, cut off `length`
// behind the nose.
void add_pod(const mjModel* m, int airframe_body, double max_len, std::vector<CrossFlowSegment>& out) {
  std::vector<int> geoms;
  for (const std::string& name : param_words(m, "body_aero.pod.geoms")) {
    const int g = airframe_geom(m, name, airframe_body, "body_aero.pod.geoms");
    if (m->geom_type[g] != mjGEOM_BOX) throw std::runtime_error("body_aero: pod geom '" + name + "' must be a box");
    geoms.push_back(g);
  }
  if (geoms.empty()) return;
  double ax0[3][3];
  geom_axes_B(m, geoms[0], ax0);
  const double* size0 = m->geom_size + 3 * geoms[0];
  const int k_long = static_cast<int>(std::max_element(size0, size0 + 3) - size0);
  double axis[3] = {ax0[k_long][0], ax0[k_long][1], ax0[k_long][2]};
  // Oriented nose -> tail: from the first geom towards the last (or the body origin).
  const double* c_first = m->geom_pos + 3 * geoms.front();
  double toward[3];
  for (int i = 0; i < 3; ++i) toward[i] = (geoms.size() > 1 ? m->geom_pos[3 * geoms.back() + i] : 0.0) - c_first[i];
  if (mju_dot3(toward, axis) < 0)
    for (double& a : axis) a = -a;

  double s_nose = 1e9;
  for (int g : geoms) s_nose = std::min(s_nose, mju_dot3(m->geom_pos + 3 * g, axis) - box_section(m, g, axis).half_axial);
  const double s_end = s_nose + param(m, "body_aero.pod.length");
  const double added_mass = param(m, "body_aero.pod.added_mass");
  double prev_area[2] = {0, 0};
  bool first = true;
  for (int g : geoms) {
    const BoxSection b = box_section(m, g, axis);
    const double* c = m->geom_pos + 3 * g;
    const double s_c = mju_dot3(c, axis);
    const double s0 = s_c - b.half_axial, s1 = std::min(s_c + b.half_axial, s_end);
    if (s1 <= s0) continue;
    CrossFlowSegment proto{};
    for (int i = 0; i < 3; ++i) {
      proto.axis_B[i] = axis[i];
      proto.e1_B[i] = b.e1[i];
      proto.e2_B[i] = b.e2[i];
    }
    proto.half_width[0] = b.half_width[0];
    proto.half_width[1] = b.half_width[1];
    proto.cd_crossflow = param(m, "body_aero.pod.cd_crossflow");
    // Cross flow along e1 meets the half width along e2, and vice versa.
    const double area[2] = {added_mass * M_PI * b.half_width[1] * b.half_width[1],
                            added_mass * M_PI * b.half_width[0] * b.half_width[0]};
    for (int i = 0; i < 2; ++i) {
      proto.added_area_growth[i] = area[i] - prev_area[i];
      prev_area[i] = area[i];
    }
    if (first) {
      proto.nose_area = 4 * b.half_width[0] * b.half_width[1];
      proto.cd_nose = param(m, "body_aero.pod.cd_nose");
      first = false;
    }
    add_segments(out, proto, c, s_c, s0, s1, max_len);
  }
}

// The landing gear: round struts (capsules, cylinders) and spherical feet.
void add_gear(const mjModel* m, int airframe_body, double max_len, std::vector<CrossFlowSegment>& out) {
  for (const std::string& name : param_words(m, "body_aero.gear.geoms")) {
    const int g = airframe_geom(m, name, airframe_body, "body_aero.gear.geoms");
    double ax[3][3];
    geom_axes_B(m, g, ax);
    const double* c = m->geom_pos + 3 * g;
    const double* size = m->geom_size + 3 * g;
    CrossFlowSegment proto{};
    proto.round = true;
    proto.half_width[0] = proto.half_width[1] = size[0];
    if (m->geom_type[g] == mjGEOM_SPHERE) {
      proto.sphere = true;
      proto.cd_sphere = param(m, "body_aero.gear.cd_sphere");
      proto.span_width = 2 * size[0];
      for (int i = 0; i < 3; ++i) proto.p_B[i] = c[i];
      out.push_back(proto);
    } else if (m->geom_type[g] == mjGEOM_CAPSULE || m->geom_type[g] == mjGEOM_CYLINDER) {
      for (int i = 0; i < 3; ++i) {
        proto.axis_B[i] = ax[2][i];
        proto.e1_B[i] = ax[0][i];
        proto.e2_B[i] = ax[1][i];
      }
      proto.cd_crossflow = param(m, "body_aero.gear.cd_crossflow");
      add_segments(out, proto, c, 0.0, -size[1], size[1], max_len);
    } else {
      throw std::runtime_error("body_aero: gear geom '" + name + "' must be a capsule, cylinder or sphere");
    }
  }
}

}  // namespace

BodyAero::BodyAero(const mjModel* m, StateLayout& layout, const RotorAero* rotors)
    : propwash_(PropwashParams::from_model(m)),
      rotors_(rotors),
      airframe_body_(require_id(m, mjOBJ_BODY, "airframe")),
      rho_(param(m, "air.density")),
      on_(effect_enabled(m, "body_aero")) {
  const double max_len = param(m, "body_aero.segment_length");
  add_pod(m, airframe_body_, max_len, segments_);
  add_gear(m, airframe_body_, max_len, segments_);

  telemetry_offset_ = layout.reserve("body_aero.telemetry", BodyAeroTelemetry::kSize);
  interval_ = steps_per_update(param(m, "body_aero.update_hz"), m->opt.timestep);
  hold_offset_ = layout.reserve("body_aero.hold", 1 + 6);
}

void BodyAero::reset(const mjModel*, mjData* d) const {
  std::fill(d->userdata + hold_offset_, d->userdata + hold_offset_ + 7, 0.0);
  std::fill(d->userdata + telemetry_offset_, d->userdata + telemetry_offset_ + BodyAeroTelemetry::kSize, 0.0);
}

void BodyAero::segment_force(const CrossFlowSegment& s, const double R[9], const double u[3], double f[3],
                             double f_start[3]) const {
  f[0] = f[1] = f[2] = 0.0;
  f_start[0] = f_start[1] = f_start[2] = 0.0;
  if (s.sphere) {
    const double k = 0.5 * rho_ * s.cd_sphere * M_PI * s.half_width[0] * s.half_width[0] * mju_norm3(u);
    for (int i = 0; i < 3; ++i) f[i] = k * u[i];
    return;
  }
  double a[3], e1[3], e2[3];
  mju_rotVecMat(a, s.axis_B, R);
  mju_rotVecMat(e1, s.e1_B, R);
  mju_rotVecMat(e2, s.e2_B, R);
  const double ua = mju_dot3(u, a);
  const double un[3] = {u[0] - ua * a[0], u[1] - ua * a[1], u[2] - ua * a[2]};
  const double un_norm = mju_norm3(un);
  if (un_norm > 1e-12) {
    const double e[3] = {un[0] / un_norm, un[1] / un_norm, un[2] / un_norm};
    const double k = 0.5 * rho_ * s.cd_crossflow * projected_width(s, e1, e2, e) * s.length_m * un_norm;
    for (int i = 0; i < 3; ++i) f[i] += k * un[i];
  }
  if (ua > 0) {  // air arriving at the nose
    const double c = std::cos(0.5 * std::atan2(un_norm, ua));
    const double g1 = rho_ * ua * c * s.added_area_growth[0] * mju_dot3(un, e1);
    const double g2 = rho_ * ua * c * s.added_area_growth[1] * mju_dot3(un, e2);
    const double axial = 0.5 * rho_ * s.cd_nose * s.nose_area * ua * ua;
    for (int i = 0; i < 3; ++i) f_start[i] = g1 * e1[i] + g2 * e2[i] + axial * a[i];
  }
}

void BodyAero::step(const mjModel* m, mjData* d, const StepContext& ctx) const {
  if (!on_) return;
  double* hold = d->userdata + hold_offset_;
  double* xfrc = d->xfrc_applied + 6 * airframe_body_;
  if (!update_due(hold[0], interval_)) {
    for (int i = 0; i < 6; ++i) xfrc[i] += hold[1 + i];
    return;
  }
  const double* R = d->xmat + 9 * airframe_body_;
  const double* p_A = d->xpos + 3 * airframe_body_;
  const double wing_normal_W[3] = {R[0], R[3], R[6]};
  const double span_W[3] = {R[1], R[4], R[7]};
  const RotorSlipstreams slip = current_slipstreams(m, d, rotors_, propwash_, *ctx.wind, wing_normal_W, rho_);

  double F[3] = {0, 0, 0}, M[3] = {0, 0, 0};  // about the world origin
  for (const CrossFlowSegment& s : segments_) {
    double p_W[3], v_W[3], w_W[3], wind_W[3];
    mju_rotVecMat(p_W, s.p_B, R);
    mju_addTo3(p_W, p_A);
    body_point_velocity_W(m, d, airframe_body_, p_W, v_W, w_W);
    ctx.wind->velocity_W(p_W, d->time, wind_W);
    double u[3];
    mju_sub3(u, wind_W, v_W);
    // Immersed and free parts (exact for a piecewise uniform slipstream).
    double a_W[3];
    mju_rotVecMat(a_W, s.axis_B, R);
    const SlipstreamSample in = slip.sample(propwash_, p_W, span_W, s.span_width, true);
    double f[3], f_start[3];
    segment_force(s, R, u, f, f_start);
    if (in.fraction > 0) {
      double u_in[3], f_in[3], f_start_in[3];
      mju_add3(u_in, u, in.dv_W);
      segment_force(s, R, u_in, f_in, f_start_in);
      for (int i = 0; i < 3; ++i) {
        f[i] = in.fraction * f_in[i] + (1 - in.fraction) * f[i];
        f_start[i] = in.fraction * f_start_in[i] + (1 - in.fraction) * f_start[i];
      }
    }
    // The section's growth acts where it changes: the segment's start.
    double p_start[3], mom[3];
    for (int i = 0; i < 3; ++i) p_start[i] = p_W[i] - 0.5 * s.length_m * a_W[i];
    mju_cross(mom, p_W, f);
    mju_addTo3(M, mom);
    mju_cross(mom, p_start, f_start);
    mju_addTo3(M, mom);
    mju_addTo3(F, f);
    mju_addTo3(F, f_start);
  }
  // xfrc_applied acts at the body's centre of mass.
  double arm[3];
  mju_cross(arm, d->xipos + 3 * airframe_body_, F);
  for (int i = 0; i < 3; ++i) {
    hold[1 + i] = F[i];
    hold[4 + i] = M[i] - arm[i];
    xfrc[i] += hold[1 + i];
    xfrc[3 + i] += hold[4 + i];
  }
  double* tel = d->userdata + telemetry_offset_;
  mju_cross(arm, p_A, F);
  double M_A[3];
  mju_sub3(M_A, M, arm);
  mju_mulMatTVec(tel + BodyAeroTelemetry::kForce, R, F, 3, 3);
  mju_mulMatTVec(tel + BodyAeroTelemetry::kMoment, R, M_A, 3, 3);
}

}  // namespace hongsim
