#include "scene_options.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "c2g/common/status.hpp"
#include "c2g/learning/learned_context.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/robot/robot_files.hpp"
#include "field_options.hpp"

namespace c2g::tool {

namespace {

// Engine messages name the fields; on the command line, also name the flag that sets each.
std::string with_flags(const std::string& message) {
  const std::string flags = flags_named_in<SourceParams, RobotSourceParams>(message);
  return flags.empty() ? message : message + " (set with " + flags + ")";
}

}  // namespace

void use_package_paths(std::vector<std::string>* folders) {
  // The URDF loader reads the search path from the environment: the flag's folders go first.
  if (folders->empty()) return;
  std::string path;
  for (const auto& p : *folders) path += (path.empty() ? "" : ":") + p;
  if (const char* env = std::getenv("C2G_PACKAGE_PATH"); env && *env) path += std::string(":") + env;
  ::setenv("C2G_PACKAGE_PATH", path.c_str(), 1);
  folders->clear();  // once
}

void SceneOptions::add(CLI::App* app, bool with_model) {
  app->add_option(
      "--package-path", package_paths,
      "folder holding the packages of a URDF's package:// mesh paths (repeatable; before $C2G_PACKAGE_PATH)");
  app->add_option("--robot", robot, "robot file, or a shipped robot's name: planar2 | arm3 (models/robots/<name>.yaml)")
      ->required();
  app->add_option("--workspace", workspace,
                  "workspace file: overhead image, depth image (16-bit PNG) or OctoMap .bt/.ot")
      ->required();
  app->add_option("--kind", kind, "workspace kind: image | depth | octomap (default: from the file name)");
  add_field_options(app, &spec.robot);
  add_field_options(app, &spec.params);
  if (with_model)
    model_opt_ = app->add_option("--model", model,
                                 "trained model directory (default: the robot's shipped model, e.g. models/planar2)");
}

void SceneOptions::resolve() {
  use_package_paths(&package_paths);
  if (resolved_) return;
  robot = resolve_robot_file(robot);
  if (model_opt_ != nullptr && !model_given() && use_default_model) model = default_model_dir(robot);
  resolved_ = true;
}

WorkspaceSpec SceneOptions::resolved_spec() {
  WorkspaceSpec s = spec;
  s.kind = kind;
  s.name = workspace;
  return s;
}

LocalScene SceneOptions::load() {
  resolve();
  robot_model = load_robot(robot);
  bytes = read_file_bytes(workspace);
  LocalScene out;
  try {
    out.scene = std::make_shared<const PlanningScene>(load_workspace(bytes, robot_model, resolved_spec()));
  } catch (const InputError& e) {
    throw InputError(with_flags(e.what()));
  }
  if (!model.empty())
    out.learned = std::make_shared<const LearnedContext>(out.scene, LearnedModel::load(model, out.scene->robot()));
  return out;
}

Config parse_config(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    if (tok == "nan" || tok == "NaN") {
      v.push_back(std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    try {
      std::size_t used = 0;
      v.push_back(std::stod(tok, &used));
      if (used != tok.size()) throw std::invalid_argument(tok);
    } catch (const std::exception&) {
      throw InputError(option + ": '" + tok + "' is not a number (expected a comma-separated list of radians)");
    }
  }
  if (v.empty()) throw InputError(option + ": no joint values");
  return Eigen::Map<Config>(v.data(), static_cast<long>(v.size()));
}

}  // namespace c2g::tool
