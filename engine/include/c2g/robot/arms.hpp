#pragma once
#include "c2g/robot/robot_model.hpp"

namespace c2g {

// The paper's 2-link planar arm in the z = 0 plane: link 1 at angle q0 from +x, link 2 at q0 + q1.
class PlanarArm : public RobotModel {
 public:
  struct Link {
    double length, radius;
  };
  PlanarArm(Eigen::Vector2d base, std::vector<Link> links, std::vector<JointLimit> limits, std::vector<int> cells);
  std::string kind() const override { return "planar"; }
  std::vector<Capsule> bodies(const Config& q) const override;
  std::vector<int> body_joint_prefix() const override;
  bool self_or_table_collision(const Config&) const override { return false; }
  std::vector<double> lever_arms() const override;
  std::vector<std::vector<double>> body_lever_arms() const override;
  void internal_clearances(const std::vector<Capsule>& bodies, double* out) const override;
  void reach_box(Eigen::Vector3d* lo, Eigen::Vector3d* hi) const override;
  Eigen::Vector3d base() const override { return {base_.x(), base_.y(), 0.0}; }
  std::shared_ptr<const RobotModel> at_base(const Eigen::Vector3d& b) const override;
  std::string definition() const override;
  const std::vector<Link>& links() const { return links_; }

 private:
  Eigen::Vector2d base_;
  std::vector<Link> links_;
};

// Yaw q0 about +z, then two pitch joints in the vertical plane at that yaw, on a column standing on a table.
class Arm3 : public RobotModel {
 public:
  struct Link {
    double length, radius;
  };
  Arm3(Eigen::Vector3d base, Link column, std::vector<Link> links, double table_z, std::vector<JointLimit> limits,
       std::vector<int> cells);
  std::string kind() const override { return "arm3"; }
  // bodies()[0] is the column, then link 1 and link 2.
  std::vector<Capsule> bodies(const Config& q) const override;
  std::vector<int> body_joint_prefix() const override { return {0, 2, 3}; }
  std::vector<std::pair<int, int>> self_pairs() const override { return {{0, 2}}; }  // the forearm and the column
  bool self_or_table_collision(const Config& q) const override;
  std::vector<double> lever_arms() const override;
  std::vector<std::vector<double>> body_lever_arms() const override;
  void internal_clearances(const std::vector<Capsule>& bodies, double* out) const override;
  void reach_box(Eigen::Vector3d* lo, Eigen::Vector3d* hi) const override;
  Eigen::Vector3d base() const override { return base_; }
  std::shared_ptr<const RobotModel> at_base(const Eigen::Vector3d& b) const override;
  std::string definition() const override;
  double table_z() const override { return table_z_; }

 private:
  Eigen::Vector3d base_;
  Link column_;
  std::vector<Link> links_;
  double table_z_;
};

}  // namespace c2g
