#pragma once
// Collision of the robot's capsules against the workspace boxes. The reference is FCL (exact per configuration);
// in front of it a certified clearance bound from the workspace's distance field (DESIGN.md section 3.1) answers most
// queries with a few lookups: a configuration whose bodies clear everything by a margin is free, and a segment is
// free while no body point can move farther than its clearance (conservative advancement). Where the bound cannot
// certify, FCL decides, at the verification resolution. Every planner uses this one checker. Thread-safe.
#include <atomic>
#include <memory>

#include "c2g/cmap/distance_field.hpp"
#include "c2g/common/types.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/workspace/workspace.hpp"

namespace c2g {

// Joint-space resolution of trajectory verification: a segment is checked at states no more than this far apart
// in any joint (radians) where it is not certified free as a whole. See README "Verification".
constexpr double kVerifyResolution = 0.01;

class CollisionChecker {
 public:
  // kFclOnly skips the certified bound (the reference, for tests and comparisons).
  enum class Mode { kCertified, kFclOnly };
  CollisionChecker(std::shared_ptr<const RobotModel> robot, const Workspace& ws, Mode mode = Mode::kCertified);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  // True when a body overlaps an occupied voxel, dips below the table, or self-collides.
  bool in_collision(const Config& q) const;
  // True when the straight joint-space segment a->b is free: certified where the clearance allows, else checked at
  // states `resolution` apart (both ends included).
  bool segment_free(const Config& a, const Config& b, double resolution = kVerifyResolution) const;
  // Index of the first waypoint whose outgoing segment fails, or -1 when the whole path is free.
  int first_invalid_segment(const Path& path, double resolution = kVerifyResolution) const;
  bool path_free(const Path& path) const { return first_invalid_segment(path) < 0; }

  // How far along a->b (0..1) the certified bound alone proves the segment free; 1 for all of it. No FCL.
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
  // Configurations decided so far: by FCL, and by the certified bound alone (for benchmarks).
  std::size_t checks() const { return fcl_checks_.load(std::memory_order_relaxed); }
  std::size_t certified_checks() const { return certified_checks_.load(std::memory_order_relaxed); }

 private:
  static constexpr int kMaxBodies = 8;
  bool fcl_collision(const Config& q) const;
  bool fcl_segment_free(const Config& a, const Config& b, double resolution) const;
  // Per-body certified clearances at q into out[0..bodies); returns the number of bodies.
  int body_clearances(const Config& q, double* out) const;

  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::shared_ptr<const RobotModel> robot_;
  DistanceField field_;
  Mode mode_;
  std::vector<std::vector<double>> arms_;  // [body][joint] lever arms of the body's axis
  mutable std::atomic<std::size_t> fcl_checks_{0}, certified_checks_{0};
};

}  // namespace c2g
