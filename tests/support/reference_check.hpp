#pragma once
// An independent collision check for tests, sharing no code with CollisionChecker: FCL's exact capsule-box test on the
// workspace's voxel boxes, one configuration at a time, at states so close together that no body point moves more
// than `step` metres between two of them. The spacing comes from the robot's reach box (every joint axis and every
// body point lie in it, so no point moves faster than the box's diagonal per radian of any joint), not from the lever
// arms under test. With `step` well below the obstacles' size and the bodies' radius, no collision fits between two
// samples.
#include <memory>
#include <random>

#include "c2g/cmap/collision_checker.hpp"
#include "c2g/common/types.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/workspace/workspace.hpp"

namespace c2g::test {

class ReferenceCheck {
 public:
  ReferenceCheck(std::shared_ptr<const RobotModel> robot, const Workspace& ws, double step = 2.5e-4);
  ~ReferenceCheck();
  bool in_collision(const Config& q) const;
  bool segment_free(const Config& a, const Config& b) const;
  bool path_free(const Path& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Draws `queries` random C-map cells (centre q, half-widths of robot's cells) and, for each one `checker` proves
// blocked throughout, expects the reference to collide at both corners and `samples` random points of the cell.
// Returns the number of proven cells, and counts in *by_robot those where the robot alone (table, self) collides.
int expect_proofs_hold(const CollisionChecker& checker, const ReferenceCheck& reference, std::mt19937_64& rng,
                       int queries, int samples, int* by_robot = nullptr);

}  // namespace c2g::test
