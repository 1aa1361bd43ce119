#include "c2g/cmap/collision_checker.hpp"

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace c2g {

struct CollisionChecker::Impl {
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> boxes;
  std::vector<std::shared_ptr<fcl::Capsuled>> capsules;  // one shape per body (sizes do not change)
};

namespace {

// Below this certified clearance (metres) conservative advancement stops and FCL takes over: steps would be tiny.
constexpr double kMinClearance = 2e-4;
// Advancement steps per segment before FCL takes over (near obstacles the certified steps shrink).
constexpr int kMaxAdvance = 24;

}  // namespace

CollisionChecker::CollisionChecker(std::shared_ptr<const RobotModel> robot, const Workspace& ws, Mode mode)
    : impl_(std::make_unique<Impl>()),
      robot_(std::move(robot)),
      field_(ws),
      mode_(mode),
      arms_(robot_->body_lever_arms()) {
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
  if (impl_->capsules.size() > kMaxBodies) throw std::invalid_argument("robot has more bodies than the checker holds");
}

CollisionChecker::~CollisionChecker() = default;

std::size_t CollisionChecker::box_count() const { return impl_->boxes.size(); }

std::size_t CollisionChecker::memory_bytes() const {
  return impl_->boxes.size() * 400 + field_.memory_bytes();  // FCL object + box + tree node: measured order
}

int CollisionChecker::body_clearances(const Config& q, double* out) const {
  const auto bodies = robot_->bodies(q);
  const int n = static_cast<int>(bodies.size());
  robot_->internal_clearances(bodies, out);
  const double h = field_.spacing();
  for (int i = 0; i < n; ++i) {
    const Capsule& c = bodies[static_cast<std::size_t>(i)];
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
    out[i] = std::min(out[i], lowest - c.radius);
  }
  return n;
}

double CollisionChecker::clearance(const Config& q) const {
  double c[kMaxBodies];
  const int n = body_clearances(q, c);
  return *std::min_element(c, c + n);
}

bool CollisionChecker::collides_throughout(const Config& q, const Eigen::VectorXd& half_width) const {
  const auto bodies = robot_->bodies(q);
  double internal[kMaxBodies];
  robot_->internal_clearances(bodies, internal);
  const double h = field_.spacing();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    double reach = 0;  // how far a point of this body's axis can move within the box
    for (int j = 0; j < half_width.size(); ++j)
      reach += arms_[i][static_cast<std::size_t>(j)] * std::abs(half_width[j]);
    if (internal[i] + reach < 0) return true;
    // A point of the axis whose signed distance stays below the radius however it moves keeps the capsule inside.
    const Capsule& c = bodies[i];
    const int k = std::max(1, static_cast<int>(std::ceil((c.b - c.a).norm() / h)));
    for (int s = 0; s <= k; ++s)
      if (field_.signed_upper(c.a + (c.b - c.a) * (s / double(k))) + reach < c.radius) return true;
  }
  return false;
}

bool CollisionChecker::in_collision(const Config& q) const {
  if (mode_ == Mode::kCertified && clearance(q) > 0) {
    certified_checks_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  return fcl_collision(q);
}

bool CollisionChecker::fcl_collision(const Config& q) const {
  fcl_checks_.fetch_add(1, std::memory_order_relaxed);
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
  if (mode_ == Mode::kFclOnly) return fcl_segment_free(a, b, resolution);
  const double t = certified_fraction(a, b);
  return t >= 1 || fcl_segment_free(a + t * (b - a), b, resolution);
}

double CollisionChecker::certified_fraction(const Config& a, const Config& b) const {
  // Conservative advancement: at a + t (b - a) every body clears everything by c_i, and while t grows by dt no point
  // of body i moves farther than dt * sum_j arm_ij |b_j - a_j|, so the part up to the first body's limit is free.
  const Eigen::VectorXd dq = b - a;
  double motion[kMaxBodies];
  const int n = static_cast<int>(arms_.size());
  for (int i = 0; i < n; ++i) {
    motion[i] = 0;
    for (int j = 0; j < dq.size(); ++j)
      motion[i] += arms_[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] * std::abs(dq[j]);
  }
  double t = 0, c[kMaxBodies];
  for (int it = 0; it < kMaxAdvance; ++it) {
    body_clearances(a + t * dq, c);
    double step = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n; ++i) {
      if (c[i] <= kMinClearance) return t;
      if (motion[i] > 0) step = std::min(step, 0.99 * c[i] / motion[i]);
    }
    certified_checks_.fetch_add(1, std::memory_order_relaxed);
    t += step;
    if (t >= 1) return 1;
  }
  return t;
}

bool CollisionChecker::fcl_segment_free(const Config& a, const Config& b, double resolution) const {
  const double span = (b - a).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(span / resolution)));
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    if (in_collision(a + t * (b - a))) return false;  // the bound first: states farther on may clear again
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
