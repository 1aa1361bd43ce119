#pragma once
// Factories of the planners behind the Planner interface (the registry in planner_registry.cpp uses these).
#include <memory>
#include <unordered_set>

#include "c2g/cmap/cmap.hpp"
#include "c2g/planning/planner.hpp"

namespace c2g {

enum class GridSearch { kDijkstra, kAStar, kAStarLazy };
std::unique_ptr<Planner> make_grid_planner(GridSearch kind);

enum class SamplingPlanner { kRRT, kRRTConnect };
std::unique_ptr<Planner> make_ompl_planner(SamplingPlanner kind);

// Learned planner: gradient following of the model's cost-to-go; with `repair`, verified and repaired by A*.
std::unique_ptr<Planner> make_c2g_planner(bool repair);

// Grid A* between free cells of `scene`'s C-map whose straight edges are checked lazily: a path is searched,
// its edges are verified, failing edges are removed and the search repeats. `from` and `to` are exact
// configurations; the path returned starts and ends with them. Used by astar and by the c2g repair.
PlannerOutput lazy_grid_astar(PlanningScene& scene, const Config& from, const Config& to, bool smooth);

// Verified shortcutting: replaces runs of waypoints by straight segments that pass the collision checker.
class CollisionChecker;
Path shortcut_path(const CollisionChecker& checker, const Path& path);

}  // namespace c2g
