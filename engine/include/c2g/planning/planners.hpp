#pragma once
// Factories of the planners behind the Planner interface, each with its settings (the registry in
// planner_registry.cpp uses the defaults), and the grid helpers the learned planner shares.
#include <memory>

#include "c2g/cmap/cmap.hpp"
#include "c2g/planning/planner.hpp"

namespace c2g {

enum class GridSearch { kDijkstra, kAStar, kAStarLazy };
struct GridSettings {
  int max_lazy_rounds = 200;  // searches after removing failing edges before giving up
};
std::unique_ptr<Planner> make_grid_planner(const std::string& name, GridSearch kind, GridSettings settings = {});

enum class SamplingPlanner { kRRT, kRRTConnect };
struct SamplingSettings {
  bool simplify = true;  // OMPL's path simplifier on the solution
};
std::unique_ptr<Planner> make_ompl_planner(const std::string& name, SamplingPlanner kind,
                                           SamplingSettings settings = {});

// Learned planner: gradient following of the model's cost-to-go; with `repair`, completed by lazy A* and, where the
// grid has no path, by RRT-Connect within the deadline. `learned` holds the model and the scene's encoding and goal
// cache (it must outlive the planner); without one the planner answers bad_request.
struct C2GSettings {
  double step_cells = 0.5;        // normalised descent step, in C-map cells (below the resolution the model learned)
  double max_step_cells = 16.0;   // steps grow up to this where the learned value keeps falling along them
  double join_cells = 4.0;        // the goal is joined by a straight checked segment from within this many cells
  int stall_steps = 8;            // steps without a new lowest value (by step_cells / 20) before a local minimum
  int boundary_steps = 48;        // 2-D: steps of 2 step_cells along an obstacle to leave a minimum by it (0: none)
  double budget_tours = 4.0;      // step budget: this many axis-aligned tours of the joint ranges
  int repair_after_checks = 40;   // c2g: candidate steps checked before the A* repair takes over (0: never)
  bool lazy_descent = true;       // c2g: a descent tested on the C-map, certified at the goal, before the certified one
  bool sampling_fallback = true;  // c2g: RRT-Connect where the grid repair finds no path
  GridSettings repair;            // the lazy A* that completes a stalled descent
};
std::unique_ptr<Planner> make_c2g_planner(const std::string& name, const LearnedContext* learned, bool repair,
                                          C2GSettings settings = {});

// Grid A* between free cells of `scene`'s C-map whose straight edges are checked lazily: a path is searched,
// its edges are verified, failing edges are removed and the search repeats. `from` and `to` are exact
// configurations; the path returned starts and ends with them. Used by astar and by the c2g repair.
PlanResult lazy_grid_astar(const PlanningScene& scene, const Config& from, const Config& to, bool smooth,
                           const Termination& stop, const GridSettings& settings = {});

// RRT-Connect within the termination condition (the complete fallback of the scene and of c2g).
PlanResult sampling_plan(const PlanningScene& scene, SamplingPlanner kind, const PlanQuery& query,
                         const SamplingSettings& settings = {});

// Verified shortcutting: replaces runs of waypoints by straight segments that pass the collision checker.
class CollisionChecker;
Path shortcut_path(const CollisionChecker& checker, const Path& path);

}  // namespace c2g
