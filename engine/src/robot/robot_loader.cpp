// Robot file loading with validation: every error names the key that is wrong.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "c2g/common/status.hpp"
#include "c2g/common/types.hpp"
#include "c2g/robot/robot_files.hpp"
#include "c2g/robot/serial_arm.hpp"
#include "urdf_robot.hpp"
#include "yaml_reader.hpp"

namespace c2g {

bool RobotModel::within_limits(const Config& q) const {
  if (q.size() != dof()) return false;
  for (int j = 0; j < dof(); ++j)
    if (!std::isfinite(q[j]) || q[j] < limits_[j].min || q[j] > limits_[j].max) return false;
  return true;
}

namespace {

struct LinkSize {
  double length, radius;
};

std::vector<LinkSize> read_links(const Reader& r, const YAML::Node& root, std::size_t count) {
  const YAML::Node links = r.need(root, "links", "links");
  if (!links.IsSequence() || links.size() != count) r.fail("links", "must list " + std::to_string(count) + " links");
  std::vector<LinkSize> out;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string p = "links[" + std::to_string(i) + "]";
    out.push_back({r.positive(r.need(links[i], "length", p + ".length"), p + ".length"),
                   r.positive(r.need(links[i], "radius", p + ".radius"), p + ".radius")});
  }
  return out;
}

}  // namespace

std::shared_ptr<RobotModel> parse_robot_yaml(const std::string& text, const std::string& source,
                                             const std::string& files_root) {
  Reader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw InputError(source + ": not a robot description (expected a mapping)");
  if (root["urdf"]) return load_urdf_robot(root, r, source, files_root);
  const std::string kind = r.need(root, "kind", "kind").as<std::string>("");
  if (kind != "planar" && kind != "arm3")
    r.fail("kind", "must be 'planar' or 'arm3' (or give 'urdf:'), got '" + kind + "'");
  const std::size_t dof = kind == "planar" ? 2 : 3;

  const YAML::Node joints = r.need(root, "joints", "joints");
  if (!joints.IsSequence() || joints.size() != dof) r.fail("joints", "must list " + std::to_string(dof) + " joints");
  std::vector<JointLimit> limits;
  for (std::size_t i = 0; i < dof; ++i) {
    const std::string p = "joints[" + std::to_string(i) + "]";
    const double lo = r.number(r.need(joints[i], "min", p + ".min"), p + ".min");
    const double hi = r.number(r.need(joints[i], "max", p + ".max"), p + ".max");
    if (lo >= hi) r.fail(p, "min must be below max");
    limits.push_back({lo, hi});
    if (joints[i]["max_velocity"])
      limits.back().max_velocity = r.positive(joints[i]["max_velocity"], p + ".max_velocity");
    if (joints[i]["max_acceleration"])
      limits.back().max_acceleration = r.positive(joints[i]["max_acceleration"], p + ".max_acceleration");
  }

  const YAML::Node cells_node = r.need(r.need(root, "cmap", "cmap"), "cells", "cmap.cells");
  if (!cells_node.IsSequence() || cells_node.size() != dof)
    r.fail("cmap.cells", "must list " + std::to_string(dof) + " cell counts");
  std::vector<int> cells;
  for (std::size_t i = 0; i < dof; ++i) {
    const double c = r.number(cells_node[i], "cmap.cells");
    if (c < 2 || c > 512 || c != std::floor(c)) r.fail("cmap.cells", "each count must be an integer in [2, 512]");
    cells.push_back(static_cast<int>(c));
  }

  // Both kinds are serial arms: one kinematics code (serial_arm.cpp) for them and for URDF robots.
  const auto links = read_links(r, root, 2);
  SerialArm::Definition d;
  d.kind = kind;
  d.name = source;
  d.limits = limits;
  d.cells = cells;
  auto joint = [](const char* name, const Eigen::Vector3d& at, const Eigen::Vector3d& axis, int q) {
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    origin.translation() = at;
    return SerialArm::Joint{name, origin, axis, q};
  };
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero(), x = Eigen::Vector3d::UnitX();
  if (kind == "planar") {
    // Link 1 leaves the base at angle q0 from +x, link 2 the end of link 1 at q0 + q1, in z = 0.
    const auto base = r.vec(r.need(root, "base", "base"), 2, "base");
    d.base.translation() = Eigen::Vector3d(base[0], base[1], 0.0);
    d.joints = {joint("shoulder", zero, Eigen::Vector3d::UnitZ(), 0),
                joint("elbow", links[0].length * x, Eigen::Vector3d::UnitZ(), 1)};
    d.bodies = {{"link1", 0, zero, links[0].length * x, links[0].radius, "capsule", 0},
                {"link2", 1, zero, links[1].length * x, links[1].radius, "capsule", 0}};
    // Every body point stays within the reach of the base and within its radius of z = 0.
    const double reach = links[0].length + links[1].length + std::max(links[0].radius, links[1].radius);
    const double rmax = std::max(links[0].radius, links[1].radius);
    d.reach_lo = d.base.translation() - Eigen::Vector3d(reach, reach, rmax);
    d.reach_hi = d.base.translation() + Eigen::Vector3d(reach, reach, rmax);
    return std::make_shared<SerialArm>(std::move(d));
  }
  // arm3: yaw q0 about +z on top of the column, then two pitch joints (about -y: a positive pitch lifts the link);
  // the forearm must not touch the column, the links must stay above the table.
  const auto base = r.vec(r.need(root, "base", "base"), 3, "base");
  const YAML::Node col = r.need(root, "column", "column");
  const double column = r.positive(r.need(col, "length", "column.length"), "column.length");
  const double column_r = r.positive(r.need(col, "radius", "column.radius"), "column.radius");
  d.table_z = r.number(r.need(r.need(root, "table", "table"), "z", "table.z"), "table.z");
  d.base.translation() = Eigen::Vector3d(base[0], base[1], base[2]);
  const Eigen::Vector3d pitch(0, -1, 0);
  d.joints = {joint("yaw", column * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(), 0),
              joint("shoulder", zero, pitch, 1), joint("elbow", links[0].length * x, pitch, 2)};
  d.bodies = {{"column", -1, zero, column * Eigen::Vector3d::UnitZ(), column_r, "capsule", 0},
              {"link1", 1, zero, links[0].length * x, links[0].radius, "capsule", 0},
              {"link2", 2, zero, links[1].length * x, links[1].radius, "capsule", 0}};
  d.self_pairs = {{0, 2}};
  const double rmax = std::max({column_r, links[0].radius, links[1].radius});
  const double reach = links[0].length + links[1].length + rmax;
  const Eigen::Vector3d b = d.base.translation(), shoulder = b + Eigen::Vector3d(0, 0, column);
  d.reach_lo = Eigen::Vector3d(b.x() - reach, b.y() - reach, std::min(d.table_z, b.z()) - rmax);
  d.reach_hi = Eigen::Vector3d(b.x() + reach, b.y() + reach, shoulder.z() + reach);
  return std::make_shared<SerialArm>(std::move(d));
}

std::shared_ptr<RobotModel> load_robot(const std::string& name_or_path) {
  const std::string path = resolve_robot_file(name_or_path);  // a shipped name such as "planar2" is looked up
  std::ifstream in(path);
  if (!in) throw InputError("cannot open robot file " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_robot_yaml(ss.str(), path);
}

}  // namespace c2g
