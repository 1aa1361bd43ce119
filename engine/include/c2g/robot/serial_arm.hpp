#pragma once
// Any serial arm: from a base frame, a chain of fixed transforms and revolute joints with any axis (as a URDF's
// `origin xyz rpy` and `axis`), capsule bodies attached to the links, an optional table plane and self-collision
// between listed pairs of bodies. The planned joints are the C-map's axes; every other joint of the chain is folded
// into the fixed transforms at its fixed value. Built from a robot file that points at a URDF (urdf_robot.hpp).
#include <Eigen/Geometry>
#include <array>

#include "c2g/robot/robot_model.hpp"

namespace c2g {

class SerialArm : public RobotModel {
 public:
  struct Joint {
    std::string name;
    Eigen::Isometry3d origin;  // from the previous planned joint's frame (after its rotation), or from the base
    Eigen::Vector3d axis;      // unit vector in the joint's frame; the joint turns about the line through its origin
    int q_index;               // which configuration coordinate (C-map axis) turns it
  };
  struct Body {
    std::string link;      // the link it covers
    int frame;             // -1: the base frame (never moves); k: the frame after planned joint k (chain order)
    Eigen::Vector3d a, b;  // axis ends in that frame (metres)
    double radius;
    std::string shape;        // what it covers ("cylinder", "sphere", "box", "mesh NAME"), for `c2g robot show`
    double shape_volume = 0;  // of that shape (m^3): the capsule's volume minus this is what it adds
  };
  // A pair of links not checked against each other, and why.
  struct Excluded {
    std::string link_a, link_b, why;
  };
  struct Definition {
    std::string kind = "serial";                             // "planar", "arm3" (built-in robot files) or "serial"
    std::string name;                                        // for messages and definition()
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // workspace <- chain root
    std::vector<Joint> joints;                               // planned joints in chain order
    std::vector<Body> bodies;
    std::vector<std::pair<int, int>> self_pairs;        // indices into bodies
    std::vector<Excluded> excluded;                     // pairs of different frames left out of self-collision
    std::vector<std::pair<std::string, double>> fixed;  // the chain's other movable joints and their values
    double table_z = std::numeric_limits<double>::quiet_NaN();
    std::vector<JointLimit> limits;  // by q index
    std::vector<int> cells;
    // A box that holds every body at every configuration, where the robot file's kind knows a tighter one than the
    // sphere around the base that reach_box() uses otherwise (NaN: none).
    Eigen::Vector3d reach_lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    Eigen::Vector3d reach_hi = reach_lo;
  };
  explicit SerialArm(Definition d);

  std::string kind() const override { return def_.kind; }
  std::vector<Capsule> bodies(const Config& q) const override;
  std::vector<int> body_joint_prefix() const override;
  bool self_or_table_collision(const Config& q) const override;
  std::vector<double> lever_arms() const override;
  std::vector<std::vector<double>> body_lever_arms() const override { return arms_; }
  // From where the joint axes are at q: a point p of a body turns about joint k at |dq_k| dist(p, axis k), and that
  // distance changes only through the joints after k (the ones before move p and the axis together), by at most their
  // lever arms: dist(p, axis k) <= its value at q + s sum_{m>k} arms[i][m] |dq_m|. Integrating over s gives
  // linear = sum_k |dq_k| max over the axis ends of dist(end, axis k) (the farthest point of a segment from a line is
  // an end) and quadratic = sum_k |dq_k| sum_{m>k} arms[i][m] |dq_m|.
  std::vector<Capsule> motion_bound(const Config& q, const Eigen::VectorXd& dq, double* linear,
                                    double* quadratic) const override;
  void internal_clearances(const std::vector<Capsule>& bodies, double* out) const override;
  std::vector<std::pair<int, int>> self_pairs() const override { return def_.self_pairs; }
  void reach_box(Eigen::Vector3d* lo, Eigen::Vector3d* hi) const override;
  Eigen::Vector3d base() const override { return def_.base.translation(); }
  std::shared_ptr<const RobotModel> at_base(const Eigen::Vector3d& base) const override;
  std::string definition() const override;
  double table_z() const override { return def_.table_z; }
  const Definition& description() const { return def_; }
  std::string joint_name(int j) const override;

  // The lever arms of a definition (see body_lever_arms()): for a body in frame f and a planned joint j up to f,
  // the distance from joint j's axis to the body's axis points is at most |t_j+1 perpendicular to the axis| +
  // |t_j+2| + ... + |t_f| + max(|a|, |b|), the t's being the translations of the fixed transforms between (each
  // later rotation keeps lengths; the first term's part along the axis does not change the distance to it); for f = j
  // it is max(|a_perp|, |b_perp|). Other joints do not move the body: 0.
  static std::vector<std::vector<double>> lever_arms_of(const Definition& d);

 private:
  // The frames after each planned joint at q (rotation, origin: at most 3 joints) and each joint's axis direction.
  struct Frames {
    std::array<Eigen::Matrix3d, 3> rot;
    std::array<Eigen::Vector3d, 3> pos, axis;
  };
  Frames frames(const Config& q) const;
  std::vector<Capsule> bodies(const Frames& f) const;
  // Signed clearance of body i (at c) above the table; +infinity without a table or for a body of the base frame.
  double table_clearance(std::size_t i, const Capsule& c) const;
  Definition def_;
  std::vector<std::vector<double>> arms_;
};

}  // namespace c2g
