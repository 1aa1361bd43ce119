#pragma once
// Exact collision of the robot's capsules against the workspace boxes with FCL. Thread-safe for queries.
#include <memory>

#include "c2g/common/types.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/workspace/workspace.hpp"

namespace c2g {

// Joint-space resolution of trajectory verification: a segment is checked at states no more than this far apart
// in any joint (radians). See README "Verification".
constexpr double kVerifyResolution = 0.01;

class CollisionChecker {
 public:
  CollisionChecker(std::shared_ptr<const RobotModel> robot, const Workspace& ws);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  // True when a body overlaps an occupied voxel, dips below the table, or self-collides.
  bool in_collision(const Config& q) const;
  // Checks the straight joint-space segment a->b at kVerifyResolution (both ends included).
  bool segment_free(const Config& a, const Config& b, double resolution = kVerifyResolution) const;
  // Index of the first waypoint whose outgoing segment fails, or -1 when the whole path is free.
  int first_invalid_segment(const Path& path, double resolution = kVerifyResolution) const;
  bool path_free(const Path& path) const { return first_invalid_segment(path) < 0; }

  const RobotModel& robot() const { return *robot_; }
  std::size_t box_count() const;
  // Number of in_collision calls so far (for benchmarks).
  std::size_t checks() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::shared_ptr<const RobotModel> robot_;
};

}  // namespace c2g
