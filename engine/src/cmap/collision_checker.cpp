#include "c2g/cmap/collision_checker.hpp"

#include <fcl/fcl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "c2g/cmap/segment_box.hpp"
#include "c2g/common/geometry.hpp"

namespace c2g {

struct CollisionChecker::Impl {
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> boxes;
  std::vector<Eigen::Vector3d> lo, hi;  // each box's exact corners (FCL's AABBs may differ by rounding)
};

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// certified_fraction(): it stops below this field clearance (metres) or after this many steps; it is a quick test.
constexpr double kFieldMinClearance = 2e-4;
constexpr int kFieldMaxAdvance = 24;
// segment_free(): a segment still unfinished after this many advancement steps is called blocked (sound, never free
// wrongly). Each step advances by at least (clearance - kContactTolerance / 2) / motion, so only a segment that runs
// within a few times (its motion / kMaxAdvance) of an obstacle for all its length gets here.
constexpr int kMaxAdvance = 4096;

// The longest advancement step (in the segment's parameter) after which a body that clears everything by `clear`
// still has not reached it: the lever arms' bound moves it at most `motion` per unit, the robot's configuration-
// dependent bound at most linear s + quadratic s^2 / 2 over a step s; either proves the step, so the longer counts.
double longest_step(double clear, double motion, double linear, double quadratic) {
  const double global = motion > 0 ? clear / motion : kInf;
  const double local =
      linear > 0 || quadratic > 0 ? 2 * clear / (linear + std::sqrt(linear * linear + 2 * quadratic * clear)) : kInf;
  return std::max(global, local);
}

// Clearance (metres) between the two bodies of a self-collision pair (negative: overlap).
double pair_clearance(const std::vector<Capsule>& bodies, const std::pair<int, int>& p) {
  const Capsule &a = bodies[static_cast<std::size_t>(p.first)], &b = bodies[static_cast<std::size_t>(p.second)];
  return std::sqrt(segment_segment_distance2(a.a, a.b, b.a, b.b)) - a.radius - b.radius;
}

// axis_distance()'s search of FCL's box tree: depth first, the nearer child first, skipping every node that cannot
// hold a box nearer to the segment than the best box so far (a lower bound of the segment's distance to the node's
// bounding box is one of its distance to every box inside; distance2() below). FCL's own collide() would hand over
// every box that meets the query box grown by the cut, however near the best one already is.
struct NearestBox {
  using Node = fcl::detail::NodeBase<fcl::AABBd>;
  const std::vector<Eigen::Vector3d>& lo;
  const std::vector<Eigen::Vector3d>& hi;
  Eigen::Vector3d a, b;
  double best2;
  double stop2;  // a box nearer than this ends the search (0: only a touching one)
  bool done = false;
  // Bounding boxes of the segment's quarters: the nearest gap between them and a box bounds the segment's distance to
  // it from below, within a quarter's diagonal, for a few comparisons (the exact distance costs tens of them).
  static constexpr int kPieces = 4;
  std::array<Eigen::Vector3d, kPieces> piece_lo, piece_hi;

  NearestBox(const std::vector<Eigen::Vector3d>& box_lo, const std::vector<Eigen::Vector3d>& box_hi,
             const Eigen::Vector3d& from, const Eigen::Vector3d& to, double cut2, double enough2)
      : lo(box_lo), hi(box_hi), a(from), b(to), best2(cut2), stop2(enough2) {
    for (int k = 0; k < kPieces; ++k) {
      const Eigen::Vector3d p = a + (b - a) * (k / double(kPieces)), q = a + (b - a) * ((k + 1) / double(kPieces));
      piece_lo[k] = p.cwiseMin(q);
      piece_hi[k] = p.cwiseMax(q);
    }
  }
  double gap2(const Eigen::Vector3d& l, const Eigen::Vector3d& h) const {
    double g = std::numeric_limits<double>::infinity();
    for (int k = 0; k < kPieces; ++k)
      g = std::min(g, (l - piece_hi[k]).cwiseMax(piece_lo[k] - h).cwiseMax(0.0).squaredNorm());
    return g;
  }
  // An internal node: that lower bound of the segment's squared distance to its box. A leaf: the squared distance to
  // the voxel box itself, exactly, where the bound leaves it in the running (else the bound, no smaller than best2).
  double distance2(const Node* n) const {
    if (!n->isLeaf()) return gap2(n->bv.min_, n->bv.max_);
    const auto i = reinterpret_cast<std::uintptr_t>(static_cast<const fcl::CollisionObjectd*>(n->data)->getUserData());
    const double g = gap2(lo[i], hi[i]);
    return g >= best2 ? g : segment_box_distance2(a, b, lo[i], hi[i]);
  }
  // A node nearer than best2 (d2 its distance2): a leaf is the new best, an internal node is searched.
  void take(const Node* n, double d2) {
    if (n->isLeaf()) {
      best2 = d2;
      done = best2 == 0 || best2 < stop2;
      return;
    }
    const Node* near = n->children[0];
    const Node* far = n->children[1];
    double dn = distance2(near), df = distance2(far);
    if (df < dn) {
      std::swap(near, far);
      std::swap(dn, df);
    }
    if (dn < best2) take(near, dn);
    if (!done && df < best2) take(far, df);
  }
};

}  // namespace

CollisionChecker::CollisionChecker(std::shared_ptr<const RobotModel> robot, const Workspace& ws, Mode mode)
    : impl_(std::make_unique<Impl>()),
      robot_(std::move(robot)),
      field_(ws),
      mode_(mode),
      arms_(robot_->body_lever_arms()),
      pairs_(robot_->self_pairs()) {
  // Runs of occupied voxels along x become one box, and a run with the same ends in the next row of the same layer
  // extends that box along y: fewer objects (a rectangle in an image is one box), the same union of solids.
  struct Run {
    int x0, x1;  // voxels [x0, x1) of the last row
    std::size_t box;
  };
  for (int z = 0; z < ws.size.z(); ++z) {
    std::vector<Run> open, next;
    for (int y = 0; y < ws.size.y(); ++y) {
      next.clear();
      int x = 0;
      while (x < ws.size.x()) {
        if (!ws.occ(x, y, z)) {
          ++x;
          continue;
        }
        const int x0 = x;
        while (x < ws.size.x() && ws.occ(x, y, z)) ++x;
        Eigen::Vector3d lo, hi;
        ws.box(x - 1, y, z, &lo, &hi);
        auto same = std::find_if(open.begin(), open.end(), [&](const Run& r) { return r.x0 == x0 && r.x1 == x; });
        if (same != open.end()) {
          impl_->hi[same->box] = hi;
          next.push_back({x0, x, same->box});
        } else {
          ws.box(x0, y, z, &lo, &hi);
          impl_->lo.push_back(lo);
          ws.box(x - 1, y, z, &lo, &hi);
          impl_->hi.push_back(hi);
          next.push_back({x0, x, impl_->lo.size() - 1});
        }
      }
      std::swap(open, next);
    }
  }
  std::vector<fcl::CollisionObjectd*> raw;
  for (std::size_t i = 0; i < impl_->lo.size(); ++i) {
    const Eigen::Vector3d ext = impl_->hi[i] - impl_->lo[i];
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = impl_->lo[i] + ext / 2;
    impl_->boxes.push_back(
        std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(ext.x(), ext.y(), ext.z()), tf));
    impl_->boxes.back()->setUserData(reinterpret_cast<void*>(static_cast<std::uintptr_t>(i)));
    raw.push_back(impl_->boxes.back().get());
  }
  impl_->manager.registerObjects(raw);
  impl_->manager.setup();
  Config mid(robot_->dof());
  for (int j = 0; j < robot_->dof(); ++j) mid[j] = (robot_->limits()[j].min + robot_->limits()[j].max) / 2;
  if (robot_->bodies(mid).size() > kMaxBodies)
    throw std::invalid_argument("robot has more bodies than the checker holds");
  // The field's bound of an axis loses at most half a voxel diagonal (query point to voxel centre; the field is
  // constant along an axis one voxel thick) plus half a sample spacing: within a diagonal of contact the exact
  // distance is worth its cost (measured: two diagonals made arm3's RRT-Connect 1.4x slower, half a diagonal cost
  // planar2's c2g-raw 2% of its successes).
  double diagonal2 = 0;
  for (int k = 0; k < 3; ++k)
    if (ws.size[k] > 1) diagonal2 += ws.voxel[k] * ws.voxel[k];
  near_ = std::max(std::sqrt(diagonal2), 2 * kContactTolerance);
}

CollisionChecker::~CollisionChecker() = default;

std::size_t CollisionChecker::box_count() const { return impl_->boxes.size(); }

std::size_t CollisionChecker::memory_bytes() const {
  return impl_->boxes.size() * 448 + field_.memory_bytes();  // FCL object + box + tree node + corners: measured order
}

std::vector<Capsule> CollisionChecker::body_bounds(const Config& q, double* axis, double* internal, const bool* skip,
                                                   const Eigen::VectorXd* dq, double* linear, double* quadratic) const {
  auto bodies = dq ? robot_->motion_bound(q, *dq, linear, quadratic) : robot_->bodies(q);
  robot_->internal_clearances(bodies, internal);
  const double h = field_.spacing();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Capsule& c = bodies[i];
    if (skip && skip[i]) {
      axis[i] = 0;
      continue;
    }
    // Walk the axis with steps of max(h, d/2) where d is the clearance at the last sample (sphere tracing): open space
    // takes a few samples. Between samples d_k and d_k+1 a distance s apart the 1-Lipschitz field is at least
    // (d_k + d_k+1 - s) / 2, which bounds the whole axis.
    const double len = (c.b - c.a).norm();
    const Eigen::Vector3d dir = len > 0 ? Eigen::Vector3d((c.b - c.a) / len) : Eigen::Vector3d::Zero();
    double at = 0, d = field_.clearance(c.a), lowest = d;
    while (at < len && lowest > c.radius) {
      const double next = std::min(len, at + std::max(h, 0.5 * d));
      const double dn = field_.clearance(c.a + next * dir);
      lowest = std::min(lowest, 0.5 * (d + dn - (next - at)));
      at = next;
      d = dn;
    }
    axis[i] = lowest;
  }
  return bodies;
}

std::vector<Capsule> CollisionChecker::body_clearances(const Config& q, double* out, const Eigen::VectorXd* dq,
                                                       double* linear, double* quadratic) const {
  double axis[kMaxBodies];
  auto bodies = body_bounds(q, axis, out, nullptr, dq, linear, quadratic);
  for (std::size_t i = 0; i < bodies.size(); ++i) out[i] = std::min(out[i], axis[i] - bodies[i].radius);
  return bodies;
}

void CollisionChecker::segment_motion(const Eigen::VectorXd& dq, double* motion) const {
  for (std::size_t i = 0; i < arms_.size(); ++i) {
    motion[i] = 0;
    for (int j = 0; j < dq.size(); ++j) motion[i] += arms_[i][static_cast<std::size_t>(j)] * std::abs(dq[j]);
  }
}

double CollisionChecker::axis_distance(const Capsule& c, double cut, double enough) const {
  exact_queries_.fetch_add(1, std::memory_order_relaxed);
  const NearestBox::Node* root = impl_->manager.getTree().getRoot();
  if (impl_->boxes.empty() || root == nullptr) return cut;
  NearestBox n(impl_->lo, impl_->hi, c.a, c.b, cut * cut, enough * enough);
  const double d2 = n.distance2(root);
  if (d2 < n.best2) n.take(root, d2);
  return std::sqrt(n.best2);
}

double CollisionChecker::box_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  return axis_distance(Capsule{a, b, 0.0}, kInf);
}

double CollisionChecker::clearance(const Config& q) const {
  double c[kMaxBodies];
  const auto bodies = body_clearances(q, c);
  double lowest = *std::min_element(c, c + bodies.size());
  for (const auto& p : pairs_) lowest = std::min(lowest, pair_clearance(bodies, p));
  return lowest;
}

bool CollisionChecker::collides_throughout(const Config& q, const Eigen::VectorXd& half_width) const {
  const auto bodies = robot_->bodies(q);
  double internal[kMaxBodies];
  robot_->internal_clearances(bodies, internal);
  const double h = field_.spacing();
  double reach[kMaxBodies];  // how far a point of each body's axis can move within the box
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    reach[i] = 0;
    for (int j = 0; j < half_width.size(); ++j)
      reach[i] += arms_[i][static_cast<std::size_t>(j)] * std::abs(half_width[j]);
  }
  for (const auto& p : pairs_)
    if (pair_clearance(bodies, p) + reach[p.first] + reach[p.second] < 0) return true;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (internal[i] + reach[i] < 0) return true;
    // A point of the axis whose signed distance stays below the radius however it moves keeps the capsule inside.
    const Capsule& c = bodies[i];
    const int k = std::max(1, static_cast<int>(std::ceil((c.b - c.a).norm() / h)));
    for (int s = 0; s <= k; ++s)
      if (field_.signed_upper(c.a + (c.b - c.a) * (s / double(k))) + reach[i] < c.radius) return true;
  }
  return false;
}

bool CollisionChecker::in_collision(const Config& q) const {
  if (mode_ == Mode::kCertified && clearance(q) > 0) {
    certified_checks_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  return exact_collision(q);
}

// A capsule overlaps a box exactly where its axis comes nearer to the box than its radius: the exact segment-to-box
// distance decides, the search ending at the first box that near (measured: planar2's reference C-map 2.5x faster
// than with FCL's capsule-box test, which the tests keep as the independent reference).
bool CollisionChecker::exact_collision(const Config& q) const {
  exact_checks_.fetch_add(1, std::memory_order_relaxed);
  if (robot_->self_or_table_collision(q)) return true;
  // A body of radius 0 (a point or a segment, as a URDF may have) collides where it touches a box: the search keeps a
  // positive cut for it.
  for (const Capsule& c : robot_->bodies(q)) {
    const double d = axis_distance(c, std::max(c.radius, 1e-9), c.radius);
    if (d < c.radius || d == 0) return true;
  }
  return false;
}

// Per body i, motion[i] = sum_j arm_ij |b_j - a_j| bounds how far any point of its axis moves while t goes from 0 to
// 1 (the lever arms hold at every configuration, so along the whole segment). At a + t (b - a) body i clears
// everything by c_i >= kContactTolerance; advancing t by (c_i - kContactTolerance / 2) / motion_i leaves it at least
// kContactTolerance / 2 clear all the way. The robot's motion_bound() at a + t (b - a) is a second bound of the same
// kind, tighter where the arm is folded: the step is the longer one that either proves. The table does not move, so
// the same bound holds for the table clearance; two bodies of a self-collision pair approach each other by at most the
// sum of their motions.
bool CollisionChecker::segment_free(const Config& a, const Config& b) const {
  const Eigen::VectorXd dq = b - a;
  double motion[kMaxBodies];
  segment_motion(dq, motion);
  return advance([&](double t) { return Config(a + t * dq); }, motion, &dq);
}

// Along a curve of joint-space speed at most 1, a point of body i moves at most sum_j arm_ij |dq_j| <= |arm_i| |dq|
// (Cauchy-Schwarz) per unit of length: the same advancement with motion_i = |arm_i| length.
bool CollisionChecker::curve_free(const std::function<Config(double)>& at, double length) const {
  const int n = static_cast<int>(arms_.size());
  double motion[kMaxBodies];
  for (int i = 0; i < n; ++i) {
    double sq = 0;
    for (double arm : arms_[static_cast<std::size_t>(i)]) sq += arm * arm;
    motion[i] = std::sqrt(sq) * length;
  }
  return advance([&](double t) { return at(t * length); }, motion, nullptr);
}

bool CollisionChecker::advance(const std::function<Config(double)>& at, const double* motion,
                               const Eigen::VectorXd* dq) const {
  const int n = static_cast<int>(arms_.size());
  // A body found near contact stays on exact distances for the rest of the segment: the field's walk along its axis
  // would take many short samples there and then lose to the exact distance anyway. `exact[i]` is its last exact
  // distance, and the cut of the next query that distance plus how far the body moved since (nothing nearer is lost).
  const bool exact_only = mode_ == Mode::kExactOnly;
  bool near[kMaxBodies];
  std::fill(near, near + kMaxBodies, exact_only);
  double exact[kMaxBodies], axis[kMaxBodies], internal[kMaxBodies];
  // The configuration-dependent bound at the current point (a segment's; a curve keeps the lever arms' bound in
  // `linear` and no quadratic term) and the distance each body can have moved over the last step.
  double linear[kMaxBodies], quadratic[kMaxBodies] = {0}, moved[kMaxBodies] = {0};
  std::copy(motion, motion + n, linear);
  double t = 0;
  for (int it = 0; it < kMaxAdvance; ++it) {
    const Config q = at(t);
    const std::vector<Capsule> bodies = body_bounds(q, axis, internal, near, dq, linear, quadratic);
    // How far body i can move over the next s of the segment (the lever arms' bound, or the local one where shorter).
    auto reach = [&](int i, double s) { return std::min(motion[i] * s, s * linear[i] + 0.5 * s * s * quadratic[i]); };
    double step = kInf;
    bool field_only = true;
    for (int i = 0; i < n; ++i) {
      const Capsule& c = bodies[static_cast<std::size_t>(i)];
      // Clearance the body needs to finish the segment (with a margin over the tolerance, so that rounding cannot
      // turn "no box within the cut" into a clearance just below it): nearer boxes matter, farther ones cannot.
      const double enough = c.radius + reach(i, 1 - t) + 2 * kContactTolerance;
      double d = axis[i];
      if (exact_only) {
        d = axis_distance(c, enough);
        field_only = false;
      } else if (near[i]) {
        d = exact[i] = axis_distance(c, std::min(enough, exact[i] + moved[i] + near_));
        field_only = false;
      } else if (d < enough && d - c.radius < near_) {
        exact[i] = axis_distance(c, std::min(enough, d + near_));
        d = std::max(d, exact[i]);
        near[i] = true;
        field_only = false;
      }
      const double ci = std::min(internal[i], d - c.radius);
      if (ci < kContactTolerance) return false;
      step = std::min(step, longest_step(ci - 0.5 * kContactTolerance, motion[i], linear[i], quadratic[i]));
    }
    for (const auto& p : pairs_) {
      const int a = p.first, b = p.second;
      const double c = pair_clearance(bodies, p);
      if (c < kContactTolerance) return false;
      step = std::min(step, longest_step(c - 0.5 * kContactTolerance, motion[a] + motion[b], linear[a] + linear[b],
                                         quadratic[a] + quadratic[b]));
    }
    if (field_only) certified_checks_.fetch_add(1, std::memory_order_relaxed);
    for (int i = 0; i < n; ++i) moved[i] = reach(i, std::min(step, 1 - t));
    t += step;
    if (t >= 1) return true;
  }
  return false;
}

double CollisionChecker::certified_fraction(const Config& a, const Config& b) const {
  // Conservative advancement on the field's bound alone (the argument of segment_free()).
  const Eigen::VectorXd dq = b - a;
  double motion[kMaxBodies];
  segment_motion(dq, motion);
  const int n = static_cast<int>(arms_.size());
  double t = 0, c[kMaxBodies], linear[kMaxBodies], quadratic[kMaxBodies];
  for (int it = 0; it < kFieldMaxAdvance; ++it) {
    const Config q = a + t * dq;
    const std::vector<Capsule> bodies = body_clearances(q, c, &dq, linear, quadratic);
    double step = kInf;
    for (int i = 0; i < n; ++i) {
      if (c[i] <= kFieldMinClearance) return t;
      step = std::min(step, longest_step(0.99 * c[i], motion[i], linear[i], quadratic[i]));
    }
    for (const auto& p : pairs_) {
      const int x = p.first, y = p.second;
      const double cp = pair_clearance(bodies, p);
      if (cp <= kFieldMinClearance) return t;
      step = std::min(
          step, longest_step(0.99 * cp, motion[x] + motion[y], linear[x] + linear[y], quadratic[x] + quadratic[y]));
    }
    certified_checks_.fetch_add(1, std::memory_order_relaxed);
    t += step;
    if (t >= 1) return 1;
  }
  return t;
}

bool CollisionChecker::collides_along(const Config& a, const Config& b) const {
  for (double t : {0.5, 0.25, 0.75})
    if (in_collision(a + t * (b - a))) return true;
  return false;
}

int CollisionChecker::first_invalid_segment(const Path& path) const {
  if (path.size() == 1) return in_collision(path[0]) ? 0 : -1;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    if (!segment_free(path[i], path[i + 1])) return static_cast<int>(i);
  return -1;
}

}  // namespace c2g
