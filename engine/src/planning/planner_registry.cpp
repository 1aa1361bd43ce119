#include "c2g/planning/planners.hpp"
#include "c2g/planning/planning_scene.hpp"

namespace c2g {

std::vector<std::string> planner_names() {
  return {"c2g", "c2g-raw", "dijkstra", "astar", "astar-lazy", "rrt", "rrtconnect"};
}

std::unique_ptr<Planner> make_planner(const std::string& name) {
  if (name == "c2g") return make_c2g_planner(true);
  if (name == "c2g-raw") return make_c2g_planner(false);
  if (name == "dijkstra") return make_grid_planner(GridSearch::kDijkstra);
  if (name == "astar") return make_grid_planner(GridSearch::kAStar);
  if (name == "astar-lazy") return make_grid_planner(GridSearch::kAStarLazy);
  if (name == "rrt") return make_ompl_planner(SamplingPlanner::kRRT);
  if (name == "rrtconnect") return make_ompl_planner(SamplingPlanner::kRRTConnect);
  return nullptr;
}

}  // namespace c2g
