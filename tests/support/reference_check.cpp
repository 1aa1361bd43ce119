#include "reference_check.hpp"

#include <fcl/fcl.h>
#include <gtest/gtest.h>

#include <cmath>

#include "c2g/cmap/collision_checker.hpp"

namespace c2g::test {

struct ReferenceCheck::Impl {
  std::shared_ptr<const RobotModel> robot;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> boxes;  // one per occupied voxel, no merging
  double joint_step = 0;                                      // radians per sample in the largest joint
};

ReferenceCheck::ReferenceCheck(std::shared_ptr<const RobotModel> robot, const Workspace& ws, double step)
    : impl_(std::make_unique<Impl>()) {
  impl_->robot = std::move(robot);
  std::vector<fcl::CollisionObjectd*> raw;
  ws.for_each_occupied([&](int x, int y, int z) {
    Eigen::Vector3d lo, hi;
    ws.box(x, y, z, &lo, &hi);
    const Eigen::Vector3d ext = hi - lo;
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = (lo + hi) / 2;
    impl_->boxes.push_back(
        std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(ext.x(), ext.y(), ext.z()), tf));
    raw.push_back(impl_->boxes.back().get());
  });
  impl_->manager.registerObjects(raw);
  impl_->manager.setup();
  Eigen::Vector3d lo, hi;
  impl_->robot->reach_box(&lo, &hi);
  // A segment moves every joint by at most the largest joint's change: a point moves at most dof * diagonal * that.
  impl_->joint_step = step / (impl_->robot->dof() * (hi - lo).norm());
}

ReferenceCheck::~ReferenceCheck() = default;

bool ReferenceCheck::in_collision(const Config& q) const {
  if (impl_->robot->self_or_table_collision(q)) return true;
  for (const Capsule& c : impl_->robot->bodies(q)) {
    const Eigen::Vector3d axis = c.b - c.a;
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    if (axis.norm() > 1e-12)
      tf.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
    tf.translation() = (c.a + c.b) / 2;
    fcl::CollisionObjectd obj(std::make_shared<fcl::Capsuled>(c.radius, axis.norm()), tf);
    fcl::DefaultCollisionData<double> data;
    impl_->manager.collide(&obj, &data, fcl::DefaultCollisionFunction<double>);
    if (data.result.isCollision()) return true;
  }
  return false;
}

bool ReferenceCheck::segment_free(const Config& a, const Config& b) const {
  const double span = (b - a).cwiseAbs().maxCoeff();
  const long steps = std::max(1L, static_cast<long>(std::ceil(span / impl_->joint_step)));
  for (long i = 0; i <= steps; ++i)
    if (in_collision(a + (b - a) * (static_cast<double>(i) / static_cast<double>(steps)))) return false;
  return true;
}

bool ReferenceCheck::path_free(const Path& path) const {
  if (path.size() == 1) return !in_collision(path[0]);
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    if (!segment_free(path[i], path[i + 1])) return false;
  return true;
}

int expect_proofs_hold(const CollisionChecker& checker, const ReferenceCheck& reference, std::mt19937_64& rng,
                       int queries, int samples, int* by_robot) {
  const RobotModel& robot = checker.robot();
  std::uniform_real_distribution<double> uni(0, 1);
  const int d = robot.dof();
  Eigen::VectorXd half(d);
  for (int j = 0; j < d; ++j) {
    const auto& l = robot.limits()[static_cast<std::size_t>(j)];
    half[j] = 0.5 * (l.max - l.min) / robot.cmap_cells()[static_cast<std::size_t>(j)];
  }
  int proven = 0;
  for (int k = 0; k < queries; ++k) {
    Config q(d);
    for (int j = 0; j < d; ++j) {
      const auto& l = robot.limits()[static_cast<std::size_t>(j)];
      q[j] = l.min + half[j] + uni(rng) * (l.max - l.min - 2 * half[j]);
    }
    if (!checker.collides_throughout(q, half)) continue;
    ++proven;
    if (by_robot) *by_robot += robot.self_or_table_collision(q);
    for (int s = 0; s < samples + 2; ++s) {
      Config p = q;
      for (int j = 0; j < d; ++j) p[j] += (2 * uni(rng) - 1) * half[j];
      if (s < 2) p = q + (s ? 1.0 : -1.0) * half;  // corners
      EXPECT_TRUE(reference.in_collision(p)) << "a cell claimed blocked throughout has a free configuration";
    }
  }
  return proven;
}

}  // namespace c2g::test
