// Robot file loading with validation: every error names the key that is wrong.
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "c2g/common/status.hpp"
#include "c2g/common/types.hpp"
#include "c2g/robot/arms.hpp"
#include "c2g/robot/robot_files.hpp"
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

template <typename Link>
std::vector<Link> read_links(const Reader& r, const YAML::Node& root, std::size_t count) {
  const YAML::Node links = r.need(root, "links", "links");
  if (!links.IsSequence() || links.size() != count) r.fail("links", "must list " + std::to_string(count) + " links");
  std::vector<Link> out;
  for (std::size_t i = 0; i < count; ++i) {
    const std::string p = "links[" + std::to_string(i) + "]";
    out.push_back({r.positive(r.need(links[i], "length", p + ".length"), p + ".length"),
                   r.positive(r.need(links[i], "radius", p + ".radius"), p + ".radius")});
  }
  return out;
}

}  // namespace

std::shared_ptr<RobotModel> parse_robot_yaml(const std::string& text, const std::string& source) {
  Reader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source + ": not valid YAML: " + e.what());
  }
  if (!root.IsMap()) throw InputError(source + ": not a robot description (expected a mapping)");
  if (root["urdf"]) return load_urdf_robot(root, r, source);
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

  if (kind == "planar") {
    const auto base = r.vec(r.need(root, "base", "base"), 2, "base");
    return std::make_shared<PlanarArm>(Eigen::Vector2d(base[0], base[1]), read_links<PlanarArm::Link>(r, root, 2),
                                       limits, cells);
  }
  const auto base = r.vec(r.need(root, "base", "base"), 3, "base");
  const YAML::Node col = r.need(root, "column", "column");
  const Arm3::Link column{r.positive(r.need(col, "length", "column.length"), "column.length"),
                          r.positive(r.need(col, "radius", "column.radius"), "column.radius")};
  const double table_z = r.number(r.need(r.need(root, "table", "table"), "z", "table.z"), "table.z");
  return std::make_shared<Arm3>(Eigen::Vector3d(base[0], base[1], base[2]), column, read_links<Arm3::Link>(r, root, 2),
                                table_z, limits, cells);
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
