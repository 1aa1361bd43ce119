#pragma once
// Collision of the robot's capsules against the workspace boxes. Configurations: a certified clearance bound from the
// workspace's distance field answers most with a few lookups, the exact distance of each body's axis to the nearest
// box (FCL's broad phase, a closed-form narrow phase) the rest. Segments: conservative advancement all the way, with
// nothing sampled. At each step every body's clearance is bounded from below, by the distance field far from contact
// and by the exact segment-to-box distance of its axis near it, and the segment advances while no body point can move
// farther than its clearance (the lever arms bound that motion). A segment is free only when the advancement reaches
// its end; it is blocked when a clearance falls below kContactTolerance. docs/design.md "Certified checks" has the
// argument. Every planner uses this one checker. Thread-safe.
#include <atomic>
#include <functional>
#include <memory>

#include "c2g/cmap/distance_field.hpp"
#include "c2g/common/types.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/workspace/workspace.hpp"

namespace c2g {

// Contact tolerance (metres). A segment called free keeps every body at least kContactTolerance / 2 from every
// occupied voxel box, the table and the robot's other bodies along all of it. A segment whose clearance comes within
// kContactTolerance of contact may be called blocked although it is free (never the other way round).
constexpr double kContactTolerance = 1e-4;

class CollisionChecker {
 public:
  // kExactOnly skips the distance field: exact distances at every advancement step and for every configuration
  // (the baseline for benchmarks).
  enum class Mode { kCertified, kExactOnly };
  CollisionChecker(std::shared_ptr<const RobotModel> robot, const Workspace& ws, Mode mode = Mode::kCertified);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  // True when a body overlaps an occupied voxel, dips below the table, or self-collides.
  bool in_collision(const Config& q) const;
  // True only when the straight joint-space segment a->b is proven free (see kContactTolerance).
  bool segment_free(const Config& a, const Config& b) const;
  // True only when the curve at(s), s in [0, length], whose joint-space speed |d at / ds| is at most 1 (an arc-length
  // parameterisation), is proven free, as a segment is.
  bool curve_free(const std::function<Config(double)>& at, double length) const;
  // True when the configuration at 1/2, 1/4 or 3/4 of a->b collides: then the segment is not free, whatever a
  // certificate would say. A quick rejection before segment_free() or certified_fraction() of a long segment that may
  // cross an obstacle: a few configuration checks where the advancement would walk up to the obstacle to find out.
  bool collides_along(const Config& a, const Config& b) const;
  // Index of the first waypoint whose outgoing segment is not proven free, or -1 when the whole path is; a path of
  // one point is checked as a configuration.
  int first_invalid_segment(const Path& path) const;
  bool path_free(const Path& path) const { return first_invalid_segment(path) < 0; }

  // Exact distance (metres) from the segment a-b to the nearest occupied box, infinity without boxes: the search that
  // decides configurations and near-contact steps, public for its test against brute force.
  double box_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  // How far along a->b (0..1) the distance field alone proves the segment free within a few advancement steps; 1 for
  // all of it. A cheap, sound, incomplete test: no exact distances.
  double certified_fraction(const Config& a, const Config& b) const;
  // Certified lower bound (metres) of the smallest clearance of any body at q from the boxes, the table and the
  // robot's other bodies; <= 0 where nothing is certified.
  double clearance(const Config& q) const;
  // True only when the robot collides at every configuration q' with |q'_j - q_j| <= half_width_j (a C-map cell):
  // some body point lies deeper in an obstacle than it can move within that box. Used to prove `unreachable`.
  bool collides_throughout(const Config& q, const Eigen::VectorXd& half_width) const;

  const RobotModel& robot() const { return *robot_; }
  const DistanceField& distance_field() const { return field_; }
  Mode mode() const { return mode_; }
  std::size_t box_count() const;
  std::size_t memory_bytes() const;
  // Configurations decided so far by exact distances; advancement steps certified by the field alone; exact distance
  // queries.
  std::size_t checks() const { return exact_checks_.load(std::memory_order_relaxed); }
  std::size_t certified_checks() const { return certified_checks_.load(std::memory_order_relaxed); }
  std::size_t exact_queries() const { return exact_queries_.load(std::memory_order_relaxed); }

 private:
  static constexpr int kMaxBodies = 32;
  bool exact_collision(const Config& q) const;
  // Conservative advancement along at(t), t in [0, 1], with motion[i] bounding how far body i moves over all of it;
  // for the segment at(t) = a + t dq (dq given) the robot's configuration-dependent motion_bound() as well.
  bool advance(const std::function<Config(double)>& at, const double* motion, const Eigen::VectorXd* dq) const;
  // Per-body bounds at q: the distance field's lower bound of each body axis's distance to the boxes (radius not
  // subtracted) into axis[], the internal clearances (table, other bodies) into internal[]; returns the bodies. Bodies
  // with skip[i] set get axis 0 (no walk); skip may be null. With dq, the robot's motion_bound(q, dq) as well.
  std::vector<Capsule> body_bounds(const Config& q, double* axis, double* internal, const bool* skip,
                                   const Eigen::VectorXd* dq = nullptr, double* linear = nullptr,
                                   double* quadratic = nullptr) const;
  // Exact distance from the axis of `c` to the nearest box, or `cut` when no box is nearer than that; with `enough`
  // > 0 the search ends at the first box nearer than `enough` and returns its distance.
  double axis_distance(const Capsule& c, double cut, double enough = 0) const;
  // Per-body certified clearances at q (field and table; not the self pairs) into out[0..bodies); returns the bodies.
  std::vector<Capsule> body_clearances(const Config& q, double* out, const Eigen::VectorXd* dq = nullptr,
                                       double* linear = nullptr, double* quadratic = nullptr) const;
  // motion[i] = sum_j arm_ij |dq_j|: how far any point of body i's axis moves along the segment a -> a + dq.
  void segment_motion(const Eigen::VectorXd& dq, double* motion) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::shared_ptr<const RobotModel> robot_;
  DistanceField field_;
  Mode mode_;
  std::vector<std::vector<double>> arms_;   // [body][joint] lever arms of the body's axis
  std::vector<std::pair<int, int>> pairs_;  // self-collision pairs
  double near_ = 0;  // below this field clearance (metres) the exact distance refines the field's bound
  mutable std::atomic<std::size_t> exact_checks_{0}, certified_checks_{0}, exact_queries_{0};
};

}  // namespace c2g
