#include <algorithm>

#include "c2g/planning/planners.hpp"
#include "c2g/planning/planning_scene.hpp"

namespace c2g {

Termination::Termination(const PlanOptions& opt) : deadline_(opt.stop_by), cancel_(opt.cancel) {
  if (opt.timeout_s > 0) deadline_ = std::min(deadline_, steady_after(opt.timeout_s));
}

double Termination::seconds_left() const {
  if (deadline_ == std::chrono::steady_clock::time_point::max()) return 1e9;
  return std::max(0.0, std::chrono::duration<double>(deadline_ - std::chrono::steady_clock::now()).count());
}

const std::vector<PlannerInfo>& planner_table() {
  static const std::vector<PlannerInfo> table = {
      {"c2g", "learned cost-to-go descent, verified, repaired by A* (then RRT-Connect) where it stalls, shortcut", true,
       [](const LearnedContext* l) { return make_c2g_planner(l, true); }},
      {"c2g-raw", "gradient following alone (every step checked); no_solution where it stalls", true,
       [](const LearnedContext* l) { return make_c2g_planner(l, false); }},
      {"dijkstra", "full grid cost-to-go from the goal on the C-map, lazy edge checks", false,
       [](const LearnedContext*) { return make_grid_planner(GridSearch::kDijkstra); }},
      {"astar", "grid A* on the C-map, lazy edge checks, shortcut", false,
       [](const LearnedContext*) { return make_grid_planner(GridSearch::kAStar); }},
      {"astar-lazy", "grid A* with collision checks during the search (no C-map), the paper's A* baseline", false,
       [](const LearnedContext*) { return make_grid_planner(GridSearch::kAStarLazy); }},
      {"rrt", "OMPL RRT with the product's checker and OMPL's simplifier", false,
       [](const LearnedContext*) { return make_ompl_planner(SamplingPlanner::kRRT); }},
      {"rrtconnect", "OMPL RRT-Connect with the product's checker and OMPL's simplifier", false,
       [](const LearnedContext*) { return make_ompl_planner(SamplingPlanner::kRRTConnect); }},
  };
  return table;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const auto& p : planner_table()) names.push_back(p.name);
  return names;
}

std::string planner_list(const char* separator) {
  std::string out;
  for (const auto& p : planner_table()) out += (out.empty() ? "" : separator) + p.name;
  return out;
}

bool planner_needs_model(const std::string& name) {
  for (const auto& p : planner_table())
    if (p.name == name) return p.needs_model;
  return false;
}

std::unique_ptr<Planner> make_planner(const std::string& name, const LearnedContext* learned) {
  for (const auto& p : planner_table())
    if (p.name == name) return p.make(learned);
  return nullptr;
}

}  // namespace c2g
