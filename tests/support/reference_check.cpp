#include "reference_check.hpp"

#include <fcl/fcl.h>

#include <cmath>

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

}  // namespace c2g::test
