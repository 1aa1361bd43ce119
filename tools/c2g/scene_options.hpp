#pragma once
// Options shared by the sub-commands that load a robot and a workspace (--robot, --workspace and its frame).
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "c2g/planning/planning_scene.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g::tool {

struct SceneOptions {
  std::string robot, workspace, kind, model;
  WorkspaceSpec spec;
  std::vector<double> base, cam_pos, cam_rpy;
  void add(CLI::App* app, bool with_model);
  // Loads the robot, reads and converts the workspace; throws InputError with the problem named.
  std::shared_ptr<PlanningScene> load();
  std::shared_ptr<RobotModel> robot_model;
  std::vector<uint8_t> bytes;
  WorkspaceSpec resolved_spec();
};

// "a,b,c" -> configuration; throws InputError naming the option on a malformed list.
Config parse_config(const std::string& text, const std::string& option);

}  // namespace c2g::tool
