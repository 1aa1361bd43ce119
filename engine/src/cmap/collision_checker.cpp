#include "c2g/cmap/collision_checker.hpp"

#include <fcl/fcl.h>

#include <atomic>
#include <cmath>

namespace c2g {

struct CollisionChecker::Impl {
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> boxes;
  std::vector<std::shared_ptr<fcl::Capsuled>> capsules;  // one shape per body (sizes do not change)
  mutable std::atomic<std::size_t> checks{0};
};

CollisionChecker::CollisionChecker(std::shared_ptr<const RobotModel> robot, const Workspace& ws)
    : impl_(std::make_unique<Impl>()), robot_(std::move(robot)) {
  // Runs of occupied voxels along x become one box: fewer objects, the same union of solids.
  std::vector<fcl::CollisionObjectd*> raw;
  for (int z = 0; z < ws.size.z(); ++z) {
    for (int y = 0; y < ws.size.y(); ++y) {
      int x = 0;
      while (x < ws.size.x()) {
        if (!ws.occ(x, y, z)) {
          ++x;
          continue;
        }
        const int x0 = x;
        while (x < ws.size.x() && ws.occ(x, y, z)) ++x;
        Eigen::Vector3d lo, hi, lo_end, hi_end;
        ws.box(x0, y, z, &lo, &hi);
        ws.box(x - 1, y, z, &lo_end, &hi_end);
        const Eigen::Vector3d ext = hi_end - lo;
        fcl::Transform3d tf = fcl::Transform3d::Identity();
        tf.translation() = lo + ext / 2;
        impl_->boxes.push_back(
            std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(ext.x(), ext.y(), ext.z()), tf));
        raw.push_back(impl_->boxes.back().get());
      }
    }
  }
  impl_->manager.registerObjects(raw);
  impl_->manager.setup();
  Config mid(robot_->dof());
  for (int j = 0; j < robot_->dof(); ++j) mid[j] = (robot_->limits()[j].min + robot_->limits()[j].max) / 2;
  for (const auto& c : robot_->bodies(mid))
    impl_->capsules.push_back(std::make_shared<fcl::Capsuled>(c.radius, (c.b - c.a).norm()));
}

CollisionChecker::~CollisionChecker() = default;

std::size_t CollisionChecker::box_count() const { return impl_->boxes.size(); }
std::size_t CollisionChecker::checks() const { return impl_->checks.load(); }

bool CollisionChecker::in_collision(const Config& q) const {
  impl_->checks.fetch_add(1, std::memory_order_relaxed);
  if (robot_->self_or_table_collision(q)) return true;
  if (impl_->boxes.empty()) return false;
  const auto bodies = robot_->bodies(q);
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Capsule& c = bodies[i];
    const Eigen::Vector3d axis = c.b - c.a;
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    if (axis.norm() > 1e-12)
      tf.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
    tf.translation() = (c.a + c.b) / 2;
    fcl::CollisionObjectd obj(impl_->capsules[i], tf);
    fcl::DefaultCollisionData<double> data;
    impl_->manager.collide(&obj, &data, fcl::DefaultCollisionFunction<double>);
    if (data.result.isCollision()) return true;
  }
  return false;
}

bool CollisionChecker::segment_free(const Config& a, const Config& b, double resolution) const {
  const double span = (b - a).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(span / resolution)));
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    if (in_collision(a + t * (b - a))) return false;
  }
  return true;
}

int CollisionChecker::first_invalid_segment(const Path& path, double resolution) const {
  if (path.size() == 1) return in_collision(path[0]) ? 0 : -1;
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
    if (!segment_free(path[i], path[i + 1], resolution)) return static_cast<int>(i);
  return -1;
}

}  // namespace c2g
