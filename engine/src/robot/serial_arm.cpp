#include "c2g/robot/serial_arm.hpp"

#include <array>
#include <sstream>

#include "c2g/common/geometry.hpp"

namespace c2g {

namespace {

// Length of the part of v perpendicular to the unit vector u.
double perpendicular(const Eigen::Vector3d& v, const Eigen::Vector3d& u) { return (v - v.dot(u) * u).norm(); }

}  // namespace

SerialArm::SerialArm(Definition d) : def_(std::move(d)) {
  if (def_.joints.size() > 3) throw std::invalid_argument("SerialArm: at most 3 planned joints");
  limits_ = def_.limits;
  cells_ = def_.cells;
  arms_ = lever_arms_of(def_);
}

std::vector<std::vector<double>> SerialArm::lever_arms_of(const Definition& d) {
  const std::size_t dof = d.joints.size();
  std::vector<std::vector<double>> arms(d.bodies.size(), std::vector<double>(dof, 0.0));
  for (std::size_t i = 0; i < d.bodies.size(); ++i) {
    const Body& b = d.bodies[i];
    const double far = std::max(b.a.norm(), b.b.norm());
    for (int j = 0; j <= b.frame; ++j) {
      const Joint& joint = d.joints[static_cast<std::size_t>(j)];
      double arm;
      if (j == b.frame) {
        arm = std::max(perpendicular(b.a, joint.axis), perpendicular(b.b, joint.axis));
      } else {
        arm = perpendicular(d.joints[static_cast<std::size_t>(j) + 1].origin.translation(), joint.axis) + far;
        for (int k = j + 2; k <= b.frame; ++k) arm += d.joints[static_cast<std::size_t>(k)].origin.translation().norm();
      }
      arms[i][static_cast<std::size_t>(joint.q_index)] = arm;
    }
  }
  return arms;
}

std::string SerialArm::joint_name(int j) const {
  for (const Joint& joint : def_.joints) {
    if (joint.q_index != j) continue;
    // A built-in kind's joints are entries of the robot file's `joints` list; a URDF's have names.
    if (def_.kind != "serial") return "joints[" + std::to_string(j) + "] (" + joint.name + ")";
    return "joint '" + joint.name + "'";
  }
  return RobotModel::joint_name(j);
}

SerialArm::Frames SerialArm::frames(const Config& q) const {
  // Each frame is the previous one times the joint's origin times its rotation (Rodrigues' formula through AngleAxis);
  // the rotation keeps the joint's axis, so its direction is the frame's before the rotation.
  Frames f;
  Eigen::Matrix3d r = def_.base.linear();
  Eigen::Vector3d p = def_.base.translation();
  for (std::size_t k = 0; k < def_.joints.size(); ++k) {
    const Joint& j = def_.joints[k];
    p += r * j.origin.translation();
    r = r * j.origin.linear();
    f.axis[k] = r * j.axis;
    r = r * Eigen::AngleAxisd(q[j.q_index], j.axis).toRotationMatrix();
    f.rot[k] = r;
    f.pos[k] = p;
  }
  return f;
}

std::vector<Capsule> SerialArm::bodies(const Frames& f) const {
  std::vector<Capsule> out;
  out.reserve(def_.bodies.size());
  const Eigen::Matrix3d base_r = def_.base.linear();
  const Eigen::Vector3d base_p = def_.base.translation();
  for (const Body& b : def_.bodies) {
    const Eigen::Matrix3d& fr = b.frame < 0 ? base_r : f.rot[static_cast<std::size_t>(b.frame)];
    const Eigen::Vector3d& fp = b.frame < 0 ? base_p : f.pos[static_cast<std::size_t>(b.frame)];
    out.push_back({fp + fr * b.a, fp + fr * b.b, b.radius});
  }
  return out;
}

std::vector<Capsule> SerialArm::bodies(const Config& q) const { return bodies(frames(q)); }

std::vector<Capsule> SerialArm::motion_bound(const Config& q, const Eigen::VectorXd& dq, double* linear,
                                             double* quadratic) const {
  const Frames f = frames(q);
  std::vector<Capsule> out = bodies(f);
  for (std::size_t i = 0; i < def_.bodies.size(); ++i) {
    const Body& b = def_.bodies[i];
    linear[i] = quadratic[i] = 0;
    if (b.frame < 0) continue;
    const Eigen::Vector3d ends[2] = {out[i].a, out[i].b};
    const std::vector<double>& arm = arms_[i];
    double later = 0;  // sum over the joints after k (up to the body's frame) of arm * |dq|
    for (std::size_t k = static_cast<std::size_t>(b.frame) + 1; k-- > 0;) {
      const int qi = def_.joints[k].q_index;
      const double w = std::abs(dq[qi]);
      double far = 0;
      for (const Eigen::Vector3d& e : ends) far = std::max(far, perpendicular(e - f.pos[k], f.axis[k]));
      linear[i] += w * far;
      quadratic[i] += w * later;
      later += w * arm[static_cast<std::size_t>(qi)];
    }
  }
  return out;
}

std::vector<int> SerialArm::body_joint_prefix() const {
  // The leading C-map axes that cover every joint up to the body's frame.
  std::vector<int> prefix;
  for (const Body& b : def_.bodies) {
    int p = 0;
    for (int j = 0; j <= b.frame; ++j) p = std::max(p, def_.joints[static_cast<std::size_t>(j)].q_index + 1);
    prefix.push_back(p);
  }
  return prefix;
}

double SerialArm::table_clearance(std::size_t i, const Capsule& c) const {
  // The base frame's bodies stand on the table.
  if (!has_table() || def_.bodies[i].frame < 0) return std::numeric_limits<double>::infinity();
  return std::min(c.a.z(), c.b.z()) - c.radius - def_.table_z;
}

void SerialArm::internal_clearances(const std::vector<Capsule>& bodies, double* out) const {
  for (std::size_t i = 0; i < bodies.size(); ++i) out[i] = table_clearance(i, bodies[i]);
}

bool SerialArm::self_or_table_collision(const Config& q) const {
  const auto b = bodies(q);
  for (std::size_t i = 0; i < b.size(); ++i)
    if (table_clearance(i, b[i]) < 0) return true;
  for (const auto& [i, k] : def_.self_pairs) {
    const Capsule &x = b[static_cast<std::size_t>(i)], &y = b[static_cast<std::size_t>(k)];
    const double r = x.radius + y.radius;
    if (segment_segment_distance2(x.a, x.b, y.a, y.b) < r * r) return true;
  }
  return false;
}

std::vector<double> SerialArm::lever_arms() const {
  std::vector<double> arms(def_.joints.size(), 0.0);
  for (const auto& body : arms_)
    for (std::size_t j = 0; j < body.size(); ++j) arms[j] = std::max(arms[j], body[j]);
  return arms;
}

void SerialArm::reach_box(Eigen::Vector3d* lo, Eigen::Vector3d* hi) const {
  if (def_.reach_lo.allFinite() && def_.reach_hi.allFinite()) {
    // Moved with the base (at_base moves the definition's base only).
    *lo = def_.reach_lo;
    *hi = def_.reach_hi;
    return;
  }
  // Every body point is within (the translations along the chain up to its frame + its farthest axis end + its
  // radius) of the base frame's origin.
  double reach = 0;
  for (const Body& b : def_.bodies) {
    double r = std::max(b.a.norm(), b.b.norm()) + b.radius;
    for (int k = 0; k <= b.frame; ++k) r += def_.joints[static_cast<std::size_t>(k)].origin.translation().norm();
    reach = std::max(reach, r);
  }
  const Eigen::Vector3d c = def_.base.translation();
  *lo = c.array() - reach;
  *hi = c.array() + reach;
}

std::shared_ptr<const RobotModel> SerialArm::at_base(const Eigen::Vector3d& base) const {
  Definition d = def_;
  Eigen::Vector3d to = base;
  if (d.kind == "planar") to.z() = 0;  // the planar arm moves in z = 0 wherever it stands
  const Eigen::Vector3d shift = to - d.base.translation();
  d.base.translation() = to;
  d.reach_lo += shift;
  d.reach_hi += shift;
  return std::make_shared<SerialArm>(std::move(d));
}

std::string SerialArm::definition() const {
  std::ostringstream s;
  s.precision(17);
  auto pose = [&](const Eigen::Isometry3d& p) {
    const Eigen::Quaterniond r(p.rotation());
    s << ' ' << p.translation().transpose() << ' ' << r.coeffs().transpose();
  };
  s << kind() << " base";
  pose(def_.base);
  for (const Joint& j : def_.joints) {
    s << " joint " << j.name << ' ' << j.q_index;
    pose(j.origin);
    s << ' ' << j.axis.transpose();
  }
  for (const Body& b : def_.bodies)
    s << " body " << b.frame << ' ' << b.a.transpose() << ' ' << b.b.transpose() << ' ' << b.radius;
  s << " pairs";
  for (const auto& [i, k] : def_.self_pairs) s << ' ' << i << '-' << k;
  s << " table " << def_.table_z << ' ' << limits_definition();
  return s.str();
}

}  // namespace c2g
