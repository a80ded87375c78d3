#include "sim/contact_gate.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace hongsim {
namespace {

constexpr int kWorldFixed = -1;
constexpr int kUnsupported = -2;
// mj_checkPos / mj_checkVel reset the state on NaN or |x| > mjMAXVAL (1e10).
constexpr double kSaneMax = 1e9;

// qpos address of the free joint that body b is rigidly fixed to, kWorldFixed if no joint
// lies between b and the world, kUnsupported otherwise (hinges, slides, balls, mocap).
int rigid_root(const mjModel* m, int body) {
  for (int b = body; b != 0; b = m->body_parentid[b]) {
    if (m->body_mocapid[b] >= 0) return kUnsupported;
    if (m->body_jntnum[b] == 0) continue;
    const int j = m->body_jntadr[b];
    if (m->body_jntnum[b] == 1 && m->jnt_type[j] == mjJNT_FREE && m->body_parentid[b] == 0)
      return m->jnt_qposadr[j];
    return kUnsupported;
  }
  return kWorldFixed;
}

double positive(double x) { return x > 0 ? x : 0; }

bool bad(double x) { return !(std::fabs(x) <= kSaneMax); }

}  // namespace

ContactGate::ContactGate(const mjModel* m) { build(m); }

void ContactGate::build(const mjModel* m) {
  contype_.assign(m->geom_contype, m->geom_contype + m->ngeom);
  conaffinity_.assign(m->geom_conaffinity, m->geom_conaffinity + m->ngeom);
  geoms_.clear();
  pairs_.clear();
  supported_ = true;

  std::vector<int> slot(m->ngeom, -1);  // geom -> index in geoms_
  auto use = [&](int g) {
    if (slot[g] < 0) {
      slot[g] = static_cast<int>(geoms_.size());
      geoms_.push_back({g, rigid_root(m, m->geom_bodyid[g])});
      if (geoms_.back().root_qposadr == kUnsupported || m->geom_type[g] == mjGEOM_HFIELD)
        supported_ = false;
    }
    return slot[g];
  };
  for (int i = 0; i < m->ngeom; ++i) {
    if (!contype_[i] && !conaffinity_[i]) continue;
    for (int j = i + 1; j < m->ngeom; ++j) {
      if (!((contype_[i] & conaffinity_[j]) || (contype_[j] & conaffinity_[i]))) continue;
      if (m->geom_bodyid[i] == m->geom_bodyid[j]) continue;  // never collided by MuJoCo
      if (m->geom_type[i] == mjGEOM_PLANE && m->geom_type[j] == mjGEOM_PLANE) continue;  // no collider
      if (rigid_root(m, m->geom_bodyid[i]) == kWorldFixed &&
          rigid_root(m, m->geom_bodyid[j]) == kWorldFixed)
        continue;  // both welded to the world: never collided by MuJoCo
      const int a = use(i), b = use(j);
      pairs_.push_back({a, b, -1});
    }
  }
  for (int p = 0; p < m->npair; ++p) {
    const int a = use(m->pair_geom1[p]), b = use(m->pair_geom2[p]);
    pairs_.push_back({a, b, p});
  }
  // Group the geoms by root (see contacts_impossible), keeping the pairs' indices valid.
  std::vector<int> order(geoms_.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return geoms_[x].root_qposadr < geoms_[y].root_qposadr;
  });
  std::vector<GeomRef> sorted;
  std::vector<int> new_index(geoms_.size());
  for (int k : order) {
    new_index[k] = static_cast<int>(sorted.size());
    sorted.push_back(geoms_[k]);
  }
  geoms_ = std::move(sorted);
  for (Pair& pr : pairs_) { pr.a = new_index[pr.a]; pr.b = new_index[pr.b]; }
  pos_W_.assign(3 * geoms_.size(), 0.0);
  normal_W_.assign(3 * geoms_.size(), 0.0);
}

bool ContactGate::contacts_impossible(const mjModel* m, const mjData* d) {
  if (std::memcmp(contype_.data(), m->geom_contype, sizeof(int) * m->ngeom) != 0 ||
      std::memcmp(conaffinity_.data(), m->geom_conaffinity, sizeof(int) * m->ngeom) != 0)
    build(m);
  if (!supported_) return false;
  for (int i = 0; i < m->nq; ++i) if (bad(d->qpos[i])) return false;
  for (int i = 0; i < m->nv; ++i) if (bad(d->qvel[i])) return false;

  // World position of each gated geom (and normal of each plane): the geom frame composed
  // up its joint-free body chain, then with the free joint's qpos pose (quaternion
  // normalised, as mj_kinematics does) or the world. geoms_ is sorted by root, so each
  // root's rotation is computed once.
  int last_root = kUnsupported;
  double q_root[4], R_root[9];
  for (std::size_t k = 0; k < geoms_.size(); ++k) {
    const int g = geoms_[k].geom;
    const bool plane = m->geom_type[g] == mjGEOM_PLANE;
    double p[3], q[4], tmp[3], qtmp[4];
    mju_copy3(p, m->geom_pos + 3 * g);
    if (plane) mju_copy4(q, m->geom_quat + 4 * g);
    for (int b = m->geom_bodyid[g]; b != 0 && m->body_jntnum[b] == 0; b = m->body_parentid[b]) {
      mju_rotVecQuat(tmp, p, m->body_quat + 4 * b);
      mju_add3(p, tmp, m->body_pos + 3 * b);
      if (plane) {
        mju_mulQuat(qtmp, m->body_quat + 4 * b, q);
        mju_copy4(q, qtmp);
      }
    }
    const int root = geoms_[k].root_qposadr;
    if (root >= 0) {
      if (root != last_root) {
        mju_copy4(q_root, d->qpos + root + 3);
        if (mju_normalize4(q_root) < mjMINVAL) return false;
        mju_quat2Mat(R_root, q_root);
        last_root = root;
      }
      const double* t = d->qpos + root;
      for (int r = 0; r < 3; ++r)
        tmp[r] = t[r] + R_root[3 * r] * p[0] + R_root[3 * r + 1] * p[1] + R_root[3 * r + 2] * p[2];
      mju_copy3(p, tmp);
      if (plane) {
        mju_mulQuat(qtmp, q_root, q);
        mju_copy4(q, qtmp);
      }
    }
    mju_copy3(pos_W_.data() + 3 * k, p);
    if (plane) {
      const double z[3] = {0, 0, 1};
      mju_rotVecQuat(normal_W_.data() + 3 * k, z, q);
    }
  }

  const bool override = m->opt.enableflags & mjENBL_OVERRIDE;
  for (const Pair& pr : pairs_) {
    const int ga = geoms_[pr.a].geom, gb = geoms_[pr.b].geom;
    double margin = pr.explicit_pair >= 0
                        ? positive(m->pair_margin[pr.explicit_pair])
                        : positive(m->geom_margin[ga]) + positive(m->geom_margin[gb]);
    if (override) margin += positive(m->opt.o_margin);
    const double need = margin + kSafety_m;
    const double* pa = pos_W_.data() + 3 * pr.a;
    const double* pb = pos_W_.data() + 3 * pr.b;
    const bool plane_a = m->geom_type[ga] == mjGEOM_PLANE, plane_b = m->geom_type[gb] == mjGEOM_PLANE;
    if (plane_a || plane_b) {
      const double* n = normal_W_.data() + 3 * (plane_a ? pr.a : pr.b);
      const double* p_plane = plane_a ? pa : pb;
      const double* p_other = plane_a ? pb : pa;
      const double r = m->geom_rbound[plane_a ? gb : ga];
      double diff[3];
      mju_sub3(diff, p_other, p_plane);
      if (!(mju_dot3(diff, n) - r > need)) return false;
    } else {
      double diff[3];
      mju_sub3(diff, pa, pb);
      const double reach = m->geom_rbound[ga] + m->geom_rbound[gb] + need;
      if (!(mju_dot3(diff, diff) > reach * reach)) return false;
    }
  }
  return true;
}

}  // namespace hongsim
