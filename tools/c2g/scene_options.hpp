#pragma once
// Options shared by the sub-commands that load a robot and a workspace (--robot, --workspace and its frame).
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "c2g/planning/planning_scene.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g {
class LearnedContext;
}

namespace c2g::tool {

// A scene loaded in this process and, when a model was given or shipped, its learned context.
struct LocalScene {
  std::shared_ptr<const PlanningScene> scene;
  std::shared_ptr<const LearnedContext> learned;
  PlanResult plan(const PlanRequest& req) const { return scene->plan(req, learned.get()); }
};

// Puts --package-path folders in front of $C2G_PACKAGE_PATH, where the URDF loader looks for package:// paths.
void use_package_paths(std::vector<std::string>* folders);

struct SceneOptions {
  std::string robot, workspace, kind, model;
  WorkspaceSpec spec;                      // its source and robot fields are flags (c2g/params)
  std::vector<std::string> package_paths;  // --package-path: folders that hold the URDF's package:// packages
  // Without --model, load() attaches the robot's shipped model when this is set (plan sets it for the learned
  // planners only: loading a model costs about 0.4 s).
  bool use_default_model = true;
  void add(CLI::App* app, bool with_model);
  // --robot as a file (a shipped name such as `planar2` is looked up, robot_files.hpp) and, without --model,
  // the robot's shipped model as `model`. Idempotent; throws InputError naming what is missing.
  void resolve();
  // True when --model was given on the command line (only this process has that model; a server has its own).
  bool model_given() const { return model_opt_ != nullptr && model_opt_->count() > 0; }
  // Loads the robot, reads and converts the workspace, loads the model; throws InputError with the problem named.
  LocalScene load();
  std::shared_ptr<const RobotModel> robot_model;
  std::vector<uint8_t> bytes;
  WorkspaceSpec resolved_spec();

 private:
  CLI::Option* model_opt_ = nullptr;
  bool resolved_ = false;
};

// "a,b,c" -> configuration; throws InputError naming the option on a malformed list.
Config parse_config(const std::string& text, const std::string& option);

}  // namespace c2g::tool
