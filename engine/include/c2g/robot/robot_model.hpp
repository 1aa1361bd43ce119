#pragma once
// A robot as the planner sees it: joint limits, a C-map resolution and capsule bodies from forward kinematics.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "c2g/common/types.hpp"

namespace c2g {

// A segment [a, b] inflated by `radius` (metres, workspace frame).
struct Capsule {
  Eigen::Vector3d a, b;
  double radius;
};

struct JointLimit {
  double min, max;  // radians
  // For timing (rad/s, rad/s^2); NaN where the robot file gives none.
  double max_velocity = std::numeric_limits<double>::quiet_NaN();
  double max_acceleration = std::numeric_limits<double>::quiet_NaN();
};

class RobotModel {
 public:
  virtual ~RobotModel() = default;
  virtual std::string kind() const = 0;
  int dof() const { return static_cast<int>(limits_.size()); }
  const std::vector<JointLimit>& limits() const { return limits_; }
  // Names of the planned joints (for messages): the URDF's, or "joint 0", "joint 1", ...
  virtual std::string joint_name(int j) const { return "joint " + std::to_string(j); }
  const std::vector<int>& cmap_cells() const { return cells_; }

  // Bodies that may touch the workspace, in the world frame.
  virtual std::vector<Capsule> bodies(const Config& q) const = 0;
  // Number of leading joints body i depends on (the fast C-map builder tabulates bodies over these only).
  virtual std::vector<int> body_joint_prefix() const = 0;
  // Collisions that do not depend on the workspace: the table plane and self-collision.
  virtual bool self_or_table_collision(const Config& q) const = 0;
  // Upper bound of how far (metres) any body point moves per radian of joint j (used to size checks).
  virtual std::vector<double> lever_arms() const = 0;
  // [body][joint]: upper bound of how far (metres) a point on body i's axis moves per radian of joint j. A body whose
  // axis clears everything by c stays free while sum_j arms[i][j] |dq_j| < c (certified checks, DESIGN 3.1).
  // The default uses lever_arms() for every body.
  virtual std::vector<std::vector<double>> body_lever_arms() const;
  // For every body i: while the configuration goes from q to q + s dq (0 <= s <= 1), no point of its axis travels
  // farther than s * linear[i] + s^2 / 2 * quadratic[i] (metres). The default is the lever arms' bound, which holds at
  // every configuration (linear = sum_j arms[i][j] |dq_j|, no quadratic term); a robot that knows where its joint axes
  // are at q gives a tighter one where the arm is folded (certified checks take the longer step either bound allows).
  // Returns bodies(q), from the same forward kinematics.
  virtual std::vector<Capsule> motion_bound(const Config& q, const Eigen::VectorXd& dq, double* linear,
                                            double* quadratic) const;
  // Signed clearance (metres) of each body from the table plane (negative: depth), for the bodies of one
  // configuration; +infinity for a body without that constraint. The table does not move, so the checker bounds a
  // body's approach to it by the body's own motion. The default, 0 for every body, proves nothing either way.
  virtual void internal_clearances(const std::vector<Capsule>& bodies, double* out) const;
  // Pairs of bodies (indices into bodies()) checked against each other for self-collision. Both may move: the checker
  // bounds their approach by the sum of their motions.
  virtual std::vector<std::pair<int, int>> self_pairs() const { return {}; }
  // Axis-aligned box that contains every body at every configuration (crop region for big workspaces).
  virtual void reach_box(Eigen::Vector3d* lo, Eigen::Vector3d* hi) const = 0;
  // Base position. Robots are immutable once loaded (scenes share them): a robot standing elsewhere, e.g. in a scan,
  // is a copy made by at_base().
  virtual Eigen::Vector3d base() const = 0;
  virtual std::shared_ptr<const RobotModel> at_base(const Eigen::Vector3d& base) const = 0;
  // Every parameter that shapes the bodies, the limits and the C-map grid, base included, as text: two robots with
  // the same definition build the same C-maps (the key of the C-map table caches).
  virtual std::string definition() const = 0;
  // Height of the table plane the robot stands on (metres), NaN for a robot without one. Workspace sources put
  // obstacles on it and do not count the table itself as one.
  virtual double table_z() const { return std::numeric_limits<double>::quiet_NaN(); }
  bool has_table() const { return !std::isnan(table_z()); }

  // Within joint limits and finite, with the right joint count.
  bool within_limits(const Config& q) const;

 protected:
  // The limits and cell counts, for definition().
  std::string limits_definition() const;
  std::vector<JointLimit> limits_;
  std::vector<int> cells_;
};

// Loads models/robots/*.yaml; throws InputError naming the offending key.
std::shared_ptr<RobotModel> load_robot(const std::string& path);
// `source_name` is the file's path (a URDF it names is found beside it); with `files_root`, every file the robot file
// makes us read must lie inside that folder (a robot sent to a server with its files).
std::shared_ptr<RobotModel> parse_robot_yaml(const std::string& yaml_text, const std::string& source_name,
                                             const std::string& files_root = "");
// The files a robot file names (its URDF and the URDF's meshes), as (name, path to read): what a server needs beside
// the robot file's text. A name is the path from the robot file's folder's parent ("robots/meshes/forearm.stl" for
// models/robots/desk6.yaml), so that package://<that folder>/ resolves there too. Empty for a robot file without a
// URDF. Throws InputError for a file outside the robot file's folder.
std::vector<std::pair<std::string, std::string>> robot_file_assets(const std::string& robot_file);

}  // namespace c2g
