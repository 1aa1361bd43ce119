#pragma once
// Pictures of a planning scene: the workspace with the robot at poses along a trajectory, beside the C-map with
// the cost-to-go heatmap (Dijkstra, and the learned one when the scene has a model) and the path on it.
#include <string>

#include "c2g/cmap/cmap.hpp"
#include "c2g/planning/planning_scene.hpp"

namespace c2g {

// 2D C-maps as an image (joint 0 across, joint 1 up); 3D as a grid of slices along joint 2.
void render_cmap_png(const std::string& path, const CMap& cmap);
// Workspace + robot poses, C-map + Dijkstra cost-to-go + path, and the learned cost-to-go if available.
void render_scene_png(const std::string& path, PlanningScene& scene, const Path& trajectory, const Config& goal);

}  // namespace c2g
