#include "fsw/control/control_math.h"

#include <algorithm>

namespace hongsim::control {

using Eigen::Quaterniond;
using Eigen::Vector2d;
using Eigen::Vector3d;

Quaterniond quat_from_two_vectors(const Vector3d& src, const Vector3d& dst) {
  constexpr double eps = 1e-5;
  Vector3d cr = src.cross(dst);
  const double dt = src.dot(dst);
  double w;
  if (cr.norm() < eps && dt < 0.0) {
    // Antiparallel: rotate by pi about an axis perpendicular to src (PX4's choice: src
    // crossed with the basis vector along src's smallest component).
    const Vector3d a = src.cwiseAbs();
    Vector3d basis;
    if (a.x() < a.y()) basis = a.x() < a.z() ? Vector3d::UnitX() : Vector3d::UnitZ();
    else basis = a.y() < a.z() ? Vector3d::UnitY() : Vector3d::UnitZ();
    w = 0.0;
    cr = src.cross(basis);
  } else {
    w = dt + std::sqrt(src.squaredNorm() * dst.squaredNorm());  // half-way quaternion
  }
  return Quaterniond(w, cr.x(), cr.y(), cr.z()).normalized();
}

Vector3d limit_tilt(const Vector3d& body_unit, const Vector3d& world_unit, double max_angle) {
  const double dot = std::clamp(body_unit.dot(world_unit), -1.0, 1.0);
  const double angle = std::min(std::acos(dot), max_angle);
  Vector3d rejection = body_unit - dot * world_unit;
  if (rejection.squaredNorm() < 1e-12) rejection = Vector3d::UnitX();  // exactly parallel
  return std::cos(angle) * world_unit + std::sin(angle) * rejection.normalized();
}

Quaterniond bodyz_to_attitude(Vector3d body_z, double yaw) {
  if (body_z.squaredNorm() < 1e-12) body_z = Vector3d::UnitZ();
  body_z.normalize();
  const Vector3d y_C(-std::sin(yaw), std::cos(yaw), 0.0);  // desired heading rotated by pi/2
  Vector3d body_x = y_C.cross(body_z);
  if (body_z.z() < 0.0) body_x = -body_x;  // keep the nose to the front when upside down
  if (std::abs(body_z.z()) < 1e-6) body_x = Vector3d::UnitZ();  // thrust horizontal: yaw unused
  body_x.normalize();
  const Vector3d body_y = body_z.cross(body_x);
  Eigen::Matrix3d R_NB;
  R_NB.col(0) = body_x;
  R_NB.col(1) = body_y;
  R_NB.col(2) = body_z;
  return Quaterniond(R_NB).normalized();
}

Vector2d constrain_xy(const Vector2d& v0, const Vector2d& v1, double max) {
  if ((v0 + v1).norm() <= max) return v0 + v1;
  if (v0.norm() >= max) return v0.normalized() * max;
  if ((v1 - v0).norm() < 0.001) return v0.normalized() * max;
  if (v0.norm() < 0.001) return v1.normalized() * max;
  // Largest s >= 0 with |v0 + s u1| = max, u1 = v1/|v1|.
  const Vector2d u1 = v1.normalized();
  const double m = u1.dot(v0);
  const double c = v0.dot(v0) - max * max;
  const double s = -m + std::sqrt(m * m - c);
  return v0 + u1 * s;
}

}  // namespace hongsim::control
