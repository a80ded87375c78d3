#pragma once
// Contact gating: a conservative, exact-by-construction test that tells, before mj_step1,
// whether MuJoCo's collision detection can find any contact at the current configuration.
// If it cannot, Simulation sets mjDSBL_CONTACT for that one mj_step1 (and restores the
// flag right after), which skips mj_collision's broad- and mid-phase - ~17 % of a Hong He
// step in flight, where the only collidable geoms (4 landing-gear feet against the floor
// and the pedestal) are far from touching anything.
//
// Why the result is identical: with no contact possible, mj_collision would return
// ncon = 0; with mjDSBL_CONTACT it returns ncon = 0 as well, and nothing else in MuJoCo
// 2.2.2 reads the flag (tests/contact_gating_test.cpp compares a drop, landing and
// take-off bit for bit with and without the gate).
//
// The test: every geom pair MuJoCo could collide (contype/conaffinity bitmask, explicit
// <pair>s; conservatively ignoring <exclude>, parent filtering and weld-body filtering,
// except pairs of two world-fixed geoms and pairs within one body, which MuJoCo never
// collides) must be separated by more than margin (+ 1 mm of safety): bounding spheres
// (geom_rbound) for two non-plane geoms, signed distance of the bounding sphere to the
// plane for plane-geom pairs. These are MuJoCo's own mid-phase rejection tests. The geom
// positions are computed here from qpos, for geoms that are fixed to the world or rigidly
// fixed to a body with a free joint (the airframe). A collidable geom anywhere else
// (behind a hinge, on a mocap body, an hfield) makes the gate always answer "possible":
// never wrong, just no speed-up. Non-finite or huge qpos/qvel (which make mj_step1 reset
// the state) also answer "possible".
//
// Everything is recomputed from the model on each call (geometry edits at run time are
// seen, provided geom_rbound still bounds the geom, as MuJoCo's own mid-phase also
// assumes); the set of collidable geoms is re-derived if contype/conaffinity change.
// No allocation per call unless the collidable set changes.
#include <mujoco/mujoco.h>

#include <vector>

namespace hongsim {

class ContactGate {
 public:
  explicit ContactGate(const mjModel* m);
  // True if mj_collision cannot generate a contact at d->qpos (kinematics not required).
  bool contacts_impossible(const mjModel* m, const mjData* d);
  // False if some collidable geom is not supported (then contacts_impossible is never true).
  bool supported() const { return supported_; }
  int n_pairs() const { return static_cast<int>(pairs_.size()); }

  static constexpr double kSafety_m = 1e-3;

 private:
  struct GeomRef {
    int geom;
    int root_qposadr;  // qpos address of the free joint it is fixed to; -1: fixed to the world
  };
  struct Pair {
    int a, b;          // indices into geoms_
    int explicit_pair; // index into m->pair_*, or -1
  };
  void build(const mjModel* m);

  std::vector<int> contype_, conaffinity_;  // the signature the pairs were built from
  std::vector<GeomRef> geoms_;
  std::vector<Pair> pairs_;
  std::vector<double> pos_W_, normal_W_;    // per geom_: centre, and z axis (planes)
  bool supported_ = true;
};

}  // namespace hongsim
