#include "c2g/robot/arms.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "c2g/common/geometry.hpp"

namespace c2g {

PlanarArm::PlanarArm(Eigen::Vector2d base, std::vector<Link> links, std::vector<JointLimit> limits,
                     std::vector<int> cells)
    : base_(base), links_(std::move(links)) {
  limits_ = std::move(limits);
  cells_ = std::move(cells);
}

std::shared_ptr<const RobotModel> PlanarArm::at_base(const Eigen::Vector3d& b) const {
  auto moved = std::make_shared<PlanarArm>(*this);
  moved->base_ = b.head<2>();
  return moved;
}

std::string PlanarArm::definition() const {
  std::ostringstream s;
  s.precision(17);
  s << kind() << " base " << base_.x() << ' ' << base_.y() << " links";
  for (const auto& l : links_) s << ' ' << l.length << ' ' << l.radius;
  s << ' ' << limits_definition();
  return s.str();
}

std::vector<Capsule> PlanarArm::bodies(const Config& q) const {
  std::vector<Capsule> out;
  Eigen::Vector3d p(base_.x(), base_.y(), 0.0);
  double angle = 0;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    angle += q[static_cast<int>(i)];
    const Eigen::Vector3d next = p + links_[i].length * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    out.push_back({p, next, links_[i].radius});
    p = next;
  }
  return out;
}

std::vector<int> PlanarArm::body_joint_prefix() const {
  std::vector<int> prefix;
  for (std::size_t i = 0; i < links_.size(); ++i) prefix.push_back(static_cast<int>(i) + 1);
  return prefix;
}

std::vector<double> PlanarArm::lever_arms() const {
  // Joint j moves every point beyond it by at most (distance to that joint) per radian.
  std::vector<double> arms(links_.size(), 0.0);
  for (std::size_t j = 0; j < links_.size(); ++j)
    for (std::size_t i = j; i < links_.size(); ++i) arms[j] += links_[i].length;
  return arms;
}

std::vector<std::vector<double>> PlanarArm::body_lever_arms() const {
  // Joint j swings link i (i >= j) about a point at most sum_{k=j..i} length_k from link i's far end.
  std::vector<std::vector<double>> arms(links_.size(), std::vector<double>(links_.size(), 0.0));
  for (std::size_t i = 0; i < links_.size(); ++i)
    for (std::size_t j = 0; j <= i; ++j)
      for (std::size_t k = j; k <= i; ++k) arms[i][j] += links_[k].length;
  return arms;
}

void PlanarArm::internal_clearances(const std::vector<Capsule>& bodies, double* out) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) out[i] = std::numeric_limits<double>::infinity();
}

void PlanarArm::reach_box(Eigen::Vector3d* lo, Eigen::Vector3d* hi) const {
  double reach = 0, rmax = 0;
  for (const auto& l : links_) {
    reach += l.length;
    rmax = std::max(rmax, l.radius);
  }
  reach += rmax;
  *lo = Eigen::Vector3d(base_.x() - reach, base_.y() - reach, -rmax);
  *hi = Eigen::Vector3d(base_.x() + reach, base_.y() + reach, rmax);
}

Arm3::Arm3(Eigen::Vector3d base, Link column, std::vector<Link> links, double table_z, std::vector<JointLimit> limits,
           std::vector<int> cells)
    : base_(base), column_(column), links_(std::move(links)), table_z_(table_z) {
  limits_ = std::move(limits);
  cells_ = std::move(cells);
}

std::shared_ptr<const RobotModel> Arm3::at_base(const Eigen::Vector3d& b) const {
  auto moved = std::make_shared<Arm3>(*this);
  moved->base_ = b;
  return moved;
}

std::string Arm3::definition() const {
  std::ostringstream s;
  s.precision(17);
  s << kind() << " base " << base_.transpose() << " column " << column_.length << ' ' << column_.radius << " links";
  for (const auto& l : links_) s << ' ' << l.length << ' ' << l.radius;
  s << " table " << table_z_ << ' ' << limits_definition();
  return s.str();
}

std::vector<Capsule> Arm3::bodies(const Config& q) const {
  const Eigen::Vector3d shoulder = base_ + Eigen::Vector3d(0, 0, column_.length);
  const double cy = std::cos(q[0]), sy = std::sin(q[0]);
  auto dir = [&](double pitch) { return Eigen::Vector3d(cy * std::cos(pitch), sy * std::cos(pitch), std::sin(pitch)); };
  const Eigen::Vector3d elbow = shoulder + links_[0].length * dir(q[1]);
  const Eigen::Vector3d tip = elbow + links_[1].length * dir(q[1] + q[2]);
  return {{base_, shoulder, column_.radius}, {shoulder, elbow, links_[0].radius}, {elbow, tip, links_[1].radius}};
}

bool Arm3::self_or_table_collision(const Config& q) const {
  const auto b = bodies(q);
  for (int i = 1; i <= 2; ++i) {
    if (std::min(b[i].a.z(), b[i].b.z()) - b[i].radius < table_z_) return true;
  }
  const double r = b[0].radius + b[2].radius;
  return segment_segment_distance2(b[0].a, b[0].b, b[2].a, b[2].b) < r * r;
}

std::vector<std::vector<double>> Arm3::body_lever_arms() const {
  // The column stands on the yaw axis and does not move. Link 1 hangs from the shoulder, which is on the yaw axis:
  // its points are at most l1 from both the yaw axis and the shoulder pitch axis. Link 2's points are at most
  // l1 + l2 from those and l2 from the elbow.
  const double l1 = links_[0].length, l2 = links_[1].length;
  return {{0, 0, 0}, {l1, l1, 0}, {l1 + l2, l1 + l2, l2}};
}

void Arm3::internal_clearances(const std::vector<Capsule>& b, double* out) const {
  out[0] = std::numeric_limits<double>::infinity();  // the column stands on the table
  for (int i = 1; i <= 2; ++i) out[i] = std::min(b[i].a.z(), b[i].b.z()) - b[i].radius - table_z_;
}

std::vector<double> Arm3::lever_arms() const {
  const double l1 = links_[0].length, l2 = links_[1].length;
  return {l1 + l2, l1 + l2, l2};
}

void Arm3::reach_box(Eigen::Vector3d* lo, Eigen::Vector3d* hi) const {
  const double r = std::max({column_.radius, links_[0].radius, links_[1].radius});
  const double reach = links_[0].length + links_[1].length + r;
  const Eigen::Vector3d shoulder = base_ + Eigen::Vector3d(0, 0, column_.length);
  *lo = Eigen::Vector3d(base_.x() - reach, base_.y() - reach, std::min(table_z_, base_.z()) - r);
  *hi = Eigen::Vector3d(base_.x() + reach, base_.y() + reach, shoulder.z() + reach);
}

}  // namespace c2g
