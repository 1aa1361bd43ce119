#include "c2g/learning/hof_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "c2g/common/status.hpp"
#include "c2g/learning/learned_model.hpp"

namespace c2g {

long HofSpec::mlp_params() const {
  const long h = arch.hidden, in = mlp_inputs();
  return (in * h + h) + (arch.layers - 1) * (h * h + h) + (h + 1);
}

float hof_value_scale(const std::vector<JointLimit>& limits) {
  double span = 0;
  for (const auto& l : limits) span += (l.max - l.min) / 2;
  return static_cast<float>(span / static_cast<double>(std::max<std::size_t>(1, limits.size())));
}

HofSpec make_hof_spec(const RobotModel& robot, const HofArchitecture& arch, bool any_arm) {
  HofSpec s;
  s.robot_kind = any_arm ? kAnyArm : robot.kind();
  s.cells = robot.cmap_cells();
  s.limits = robot.limits();
  s.arch = arch;
  s.value_scale = hof_value_scale(s.limits);
  return s;
}

std::string hof_spec_yaml(const HofSpec& s) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "format" << YAML::Value << "c2g-hof-1";
  e << YAML::Key << "robot_kind" << YAML::Value << s.robot_kind;
  e << YAML::Key << "cells" << YAML::Value << YAML::Flow << s.cells;
  if (!s.any_arm()) {  // an any-arm model takes both from the robot it serves
    e << YAML::Key << "limits" << YAML::Value << YAML::BeginSeq;
    for (const auto& l : s.limits) e << YAML::Flow << std::vector<double>{l.min, l.max};
    e << YAML::EndSeq;
    e << YAML::Key << "value_scale" << YAML::Value << s.value_scale;
  }
  e << YAML::Key << "hidden" << YAML::Value << s.arch.hidden;
  e << YAML::Key << "layers" << YAML::Value << s.arch.layers;
  e << YAML::Key << "trunk" << YAML::Value << s.arch.trunk;
  e << YAML::Key << "branch" << YAML::Value << s.arch.branch;
  e << YAML::Key << "latent" << YAML::Value << s.arch.latent;
  e << YAML::Key << "goal_head" << YAML::Value << s.arch.goal_head;
  e << YAML::Key << "goal_hidden" << YAML::Value << s.arch.goal_hidden;
  e << YAML::EndMap;
  return e.c_str();
}

namespace {

// model.yaml's keys, each checked for its type and range.
struct ModelYaml {
  HofArchitecture arch;
  std::string kind;
  std::vector<int> cells;
  std::vector<std::vector<double>> limits;
  YAML::Node root;
};

ModelYaml parse_model_yaml(const std::string& dir) {
  const std::string yaml_path = dir + "/model.yaml";
  if (!std::filesystem::exists(yaml_path)) throw InputError("model directory " + dir + " has no model.yaml");
  YAML::Node y;
  try {
    y = YAML::LoadFile(yaml_path);
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path + ": not valid YAML: " + e.what());
  }
  if (!y.IsMap() || !y["format"] || !y["format"].IsScalar() || y["format"].as<std::string>() != "c2g-hof-1")
    throw InputError(yaml_path + ": not a c2g-hof-1 model description");
  // Every key is read inside one try (a key of the wrong type names itself).
  auto integer = [&](const char* key, int lo, int hi, const int* fallback) {
    const YAML::Node n = y[key];
    if (!n && fallback) return *fallback;
    int v = 0;
    bool ok = n && n.IsScalar();
    try {
      if (ok) v = n.as<int>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
    if (!ok) throw InputError(yaml_path + ": key '" + key + "': missing or not an integer");
    if (v < lo || v > hi)
      throw InputError(yaml_path + ": key '" + key + "': " + std::to_string(v) + " is outside [" + std::to_string(lo) +
                       ", " + std::to_string(hi) + "]");
    return v;
  };
  HofArchitecture arch;
  arch.hidden = integer("hidden", 1, C2GFunction::kMaxWidth, nullptr);
  arch.layers = integer("layers", 1, C2GFunction::kMaxLayers - 1, nullptr);
  arch.trunk = integer("trunk", 2, 1024, nullptr);
  arch.branch = integer("branch", 1, 1024, nullptr);
  arch.latent = integer("latent", 1, 4096, nullptr);
  arch.goal_hidden = integer("goal_hidden", 1, 4096, &arch.goal_hidden);
  std::string kind;
  std::vector<int> cells;
  std::vector<std::vector<double>> limits;
  try {
    arch.goal_head = y["goal_head"].as<std::string>("full");  // models before the first_layer head
    kind = y["robot_kind"].as<std::string>("");
    if (y["cells"]) cells = y["cells"].as<std::vector<int>>();
    if (y["limits"]) limits = y["limits"].as<std::vector<std::vector<double>>>();
  } catch (const YAML::Exception& e) {
    throw InputError(yaml_path + ": key goal_head, robot_kind, cells or limits has the wrong type: " + e.what());
  }
  if (arch.goal_head != "full" && arch.goal_head != "first_layer")
    throw InputError(yaml_path + ": unknown goal_head '" + arch.goal_head + "' (known: full, first_layer)");
  return {arch, kind, cells, limits, y};
}

}  // namespace

HofArchitecture read_hof_architecture(const std::string& dir) { return parse_model_yaml(dir).arch; }

HofSpec read_hof_spec(const std::string& dir, const RobotModel& robot) {
  const std::string yaml_path = dir + "/model.yaml";
  const ModelYaml m = parse_model_yaml(dir);
  const HofArchitecture& arch = m.arch;
  const std::string& kind = m.kind;
  const std::vector<int>& cells = m.cells;
  const auto& limits = m.limits;
  const YAML::Node& y = m.root;
  const bool any_arm = kind == kAnyArm;
  HofSpec spec = make_hof_spec(robot, arch, any_arm);
  if (!any_arm && kind != robot.kind())
    throw InputError(dir + ": the model is for a '" + kind + "' robot, not '" + robot.kind() + "'");
  auto list = [](const std::vector<int>& v) {
    std::string s;
    for (int c : v) s += (s.empty() ? "" : ", ") + std::to_string(c);
    return "[" + s + "]";
  };
  if (any_arm && cells.size() != robot.cmap_cells().size())
    throw InputError(dir + ": the model serves arms of " + std::to_string(cells.size()) +
                     " planned joints; the robot has " + std::to_string(robot.dof()));
  if (cells != robot.cmap_cells())
    throw InputError(dir + ": the model was trained on C-maps of " + list(cells) +
                     " cells; the robot file's cmap.cells is " + list(robot.cmap_cells()));
  for (int c : cells)
    if (c % 16 != 0) throw InputError(yaml_path + ": the HOF encoder needs C-map cell counts divisible by 16");
  for (std::size_t j = 0; j < spec.limits.size() && !any_arm; ++j) {
    const auto l = limits.size() == spec.limits.size() ? limits[j] : std::vector<double>{};
    if (l.size() != 2 || std::abs(l[0] - spec.limits[j].min) > 1e-6 || std::abs(l[1] - spec.limits[j].max) > 1e-6)
      throw InputError(dir + ": the model's joint limits differ from the robot file's (joint " + std::to_string(j) +
                       ")");
  }
  try {
    if (!any_arm) spec.value_scale = y["value_scale"].as<float>(spec.value_scale);
  } catch (const YAML::Exception&) {
    throw InputError(yaml_path + ": key 'value_scale': not a number");
  }
  if (!std::isfinite(spec.value_scale) || !(spec.value_scale > 0))
    throw InputError(yaml_path + ": key 'value_scale': must be a positive finite number");
  // The weight generator (latent x MLP parameters) dominates; 64 M parameters is 256 MB, 7x the shipped arm3 model.
  constexpr double kMaxParameters = 64e6;
  const double generator = static_cast<double>(arch.latent) * static_cast<double>(spec.mlp_params());
  if (generator > kMaxParameters)
    throw InputError(yaml_path + ": keys hidden, layers and latent make a weight generator of " +
                     std::to_string(static_cast<long>(generator)) + " parameters, above the limit of 64,000,000");
  return spec;
}

}  // namespace c2g
