#include "physics/propwash.h"

#include <algorithm>
#include <cmath>

#include "sim/params.h"

namespace hongsim {
namespace {

double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Antiderivative of the edge ramp C(x) = clamp(x/delta + 1/2, 0, 1).
double ramp_integral(double x, double delta) {
  if (x <= -0.5 * delta) return 0.0;
  if (x >= 0.5 * delta) return x;
  const double y = x + 0.5 * delta;
  return y * y / (2 * delta);
}

// Antiderivative in u (distance along the strip from the point nearest the axis) of the
// profile P(u) = C(h - |u|), h = half chord of the strip line inside the tube.
double profile_integral(double u, double h, double delta) {
  return u <= 0 ? ramp_integral(h + u, delta) : 2 * ramp_integral(h, delta) - ramp_integral(h - u, delta);
}

}  // namespace

PropwashParams PropwashParams::from_model(const mjModel* m) {
  PropwashParams p;
  p.enabled = effect_enabled(m, "propwash");
  p.contraction_model = static_cast<int>(param(m, "propwash.contraction_model"));
  p.edge_width_ratio = param(m, "propwash.edge_width_ratio");
  p.edge_growth = param(m, "propwash.edge_growth");
  p.swirl = param(m, "propwash.swirl");
  p.swirl_core_ratio = param(m, "propwash.swirl_core_ratio");
  p.wake_skew = param(m, "propwash.wake_skew");
  p.upstream_extent = param(m, "propwash.upstream_extent");
  p.jet_lift_factor = param(m, "propwash.jet_lift_factor");
  return p;
}

double slipstream_increment(const PropwashParams& p, double v_i, double R, double s) {
  if (p.contraction_model == 2) return s > 0 ? 2 * v_i : 0.0;
  const double up = p.upstream_extent * R;
  if (s <= -up) return 0.0;
  const double raw = v_i * (1 + s / std::sqrt(R * R + s * s));
  const double fade = s >= -0.5 * up ? 1.0 : (s + up) / (0.5 * up);
  return raw * fade;
}

double slipstream_radius(const PropwashParams& p, double v_i, double V, double R, double s) {
  const double far = p.contraction_model == 2 ? 2 * v_i : v_i * (1 + s / std::sqrt(R * R + s * s));
  if (v_i <= 0) return R;
  return std::min(R * std::sqrt((V + v_i) / std::max(V + far, 1e-9)), 2 * R);
}

SlipstreamTube make_slipstream_tube(const PropwashParams& p, const double hub_W[3], const double axis_W[3],
                                    double R, double v_i, const double u_W[3], const double wing_normal_W[3],
                                    double spin_sign, double shaft_torque, double rho) {
  SlipstreamTube t;
  for (int i = 0; i < 3; ++i) {
    t.hub_W[i] = hub_W[i];
    t.axis_W[i] = axis_W[i];
    t.swirl_axis_W[i] = spin_sign * axis_W[i];
  }
  t.radius_m = R;
  t.v_induced = std::max(v_i, 0.0);
  const double u_axis = dot3(u_W, axis_W);
  t.v_axial = std::max(-u_axis, 0.0);
  // Cross flow without its axial and wing-normal parts.
  double c[3];
  for (int i = 0; i < 3; ++i) c[i] = u_W[i] - u_axis * axis_W[i];
  const double cn = dot3(c, wing_normal_W);
  for (int i = 0; i < 3; ++i) c[i] -= cn * wing_normal_W[i];
  const double convect = std::max(t.v_axial + 1.5 * t.v_induced, 0.5);
  for (int i = 0; i < 3; ++i) t.skew_W[i] = p.wake_skew * c[i] / convect;
  t.skew_norm = std::sqrt(dot3(t.skew_W, t.skew_W));
  t.swirl_m_s = t.v_induced > 0
                    ? p.swirl * 3 * std::fabs(shaft_torque) / (2 * M_PI * rho * (t.v_axial + t.v_induced) * R * R * R)
                    : 0.0;
  return t;
}

SlipstreamSample sample_slipstream(const PropwashParams& p, const SlipstreamTube& t, const double p_W[3],
                                   const double span_W[3], double width, bool with_swirl) {
  SlipstreamSample out{0.0, {0, 0, 0}};
  if (!p.enabled || t.v_induced <= 0) return out;
  const double* n = t.axis_W;
  const double R = t.radius_m;
  const double rel[3] = {p_W[0] - t.hub_W[0], p_W[1] - t.hub_W[1], p_W[2] - t.hub_W[2]};
  const double s = -dot3(rel, n);  // downstream distance
  const double up = p.contraction_model == 2 ? 0.0 : p.upstream_extent * R;
  if (s <= -up) return out;
  const double drift = std::max(s, 0.0);
  // Cheap rejection of strips far from the tube (radius <= 2 R): most of them.
  const double delta = R * p.edge_width_ratio + p.edge_growth * drift;
  const double reach = (s > 0 ? R : 2 * R) + drift * t.skew_norm + 0.5 * width + delta;  // r <= R behind
  if (dot3(rel, rel) - s * s > reach * reach) return out;
  double dv, r;
  if (p.contraction_model == 2) {
    dv = 2 * t.v_induced;
    r = R * std::sqrt((t.v_axial + t.v_induced) / (t.v_axial + dv));
  } else {
    const double law = 1 + s / std::sqrt(R * R + s * s);  // dv / v_i before the upstream fade
    dv = t.v_induced * law * (s >= -0.5 * up ? 1.0 : (s + up) / (0.5 * up));
    r = std::min(R * std::sqrt((t.v_axial + t.v_induced) / (t.v_axial + t.v_induced * law)), 2 * R);
  }
  if (dv <= 0) return out;
  // Offset of the strip centre from the (skewed) centreline, in the cross-section plane.
  double q[3];
  for (int i = 0; i < 3; ++i) q[i] = rel[i] + s * n[i] - drift * t.skew_W[i];
  const double qn = dot3(q, n);
  for (int i = 0; i < 3; ++i) q[i] -= qn * n[i];
  const double rho2 = dot3(q, q);
  double e[3];
  const double en = dot3(span_W, n);
  for (int i = 0; i < 3; ++i) e[i] = span_W[i] - en * n[i];
  const double e2 = dot3(e, e);
  double fraction;
  if (e2 < 0.01 || width <= 0) {
    // Strip span along the slipstream: point test at the centre.
    const double x = r - std::sqrt(rho2);
    fraction = delta > 0 ? std::clamp(x / delta + 0.5, 0.0, 1.0) : (x >= 0 ? 1.0 : 0.0);
  } else {
    const double el = std::sqrt(e2);
    const double t0 = -dot3(q, e) / e2;               // along-span offset of the nearest point
    const double d2 = std::max(rho2 - t0 * t0 * e2, 0.0);  // squared distance of the line
    const double dl = std::sqrt(d2);
    const double h = (dl < r ? std::sqrt(r * r - d2) : r - dl) / el;
    const double dt = std::max(delta / el, 1e-9);
    const double a = -0.5 * width - t0, b = 0.5 * width - t0;
    fraction = std::clamp((profile_integral(b, h, dt) - profile_integral(a, h, dt)) / width, 0.0, 1.0);
  }
  if (fraction <= 0) return out;
  out.fraction = fraction;
  for (int i = 0; i < 3; ++i) out.dv_W[i] = -dv * n[i];
  if (with_swirl && t.swirl_m_s > 0 && s > 0) {
    // Uniform v_theta (scaled by R/r(s) downstream), linear inside the core.
    const double v_theta = t.swirl_m_s * R / r;
    const double rc = p.swirl_core_ratio * r;
    const double scale = v_theta / std::max(std::sqrt(rho2), rc);
    double w[3];
    mju_cross(w, t.swirl_axis_W, q);  // |w| = distance from the axis, along e_theta
    for (int i = 0; i < 3; ++i) out.dv_W[i] += scale * w[i];
  }
  return out;
}

}  // namespace hongsim
