#pragma once
// Pictures of a planning scene: the workspace with the robot at poses along a trajectory, beside the C-map with
// the cost-to-go heatmap (Dijkstra, and the learned one when a learned context is given) and the path on it. Every
// panel has named axes with ticks (joints in radians, workspace in metres), cost-to-go panels a colour bar, and
// start and goal are marked and labelled.
#include <string>
#include <vector>

#include "c2g/cmap/cmap.hpp"
#include "c2g/planning/planning_scene.hpp"

namespace c2g {

// Axis names of the C-map pictures, e.g. "q0 shoulder (rad)"; one per joint of the robot kind.
std::vector<std::string> joint_axis_names(const std::string& robot_kind, int dof);

// 2D C-maps as an image (joint 0 across, joint 1 up); 3D as a grid of slices along joint 2. `robot_kind` names
// the axes ("" = q0, q1, q2).
void render_cmap_png(const std::string& path, const CMap& cmap, const std::string& robot_kind = "");
// Workspace + robot poses, C-map + Dijkstra cost-to-go + path, and the learned cost-to-go when `learned` (the
// scene's learned context) is given. `start` (when not given, the trajectory's first point) and `goal` are marked
// wherever they are drawn.
void render_scene_png(const std::string& path, const PlanningScene& scene, const Path& trajectory, const Config& goal,
                      const Config& start = Config(), const LearnedContext* learned = nullptr);

}  // namespace c2g
