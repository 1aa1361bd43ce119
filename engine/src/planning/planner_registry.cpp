#include <algorithm>
#include <cmath>
#include <sstream>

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

namespace {

// A setting's value from `s`, else its default.
double value(const PlannerSettings& s, const std::string& name, double fallback) {
  auto it = s.find(name);
  return it == s.end() ? fallback : it->second;
}

std::vector<SettingInfo> grid_settings() {
  const GridSettings d;
  return {{"max_lazy_rounds", static_cast<double>(d.max_lazy_rounds), 1, 1e5, true,
           "searches after removing edges that failed their check, before no_solution"}};
}
GridSettings grid_of(const PlannerSettings& s) {
  GridSettings g;
  g.max_lazy_rounds = static_cast<int>(value(s, "max_lazy_rounds", g.max_lazy_rounds));
  return g;
}

std::vector<SettingInfo> sampling_settings() {
  return {{"simplify", SamplingSettings{}.simplify ? 1.0 : 0.0, 0, 1, true, "OMPL's simplifier on the solution (1/0)"}};
}
SamplingSettings sampling_of(const PlannerSettings& s) {
  SamplingSettings o;
  o.simplify = value(s, "simplify", o.simplify ? 1 : 0) != 0;
  return o;
}

std::vector<SettingInfo> c2g_settings() {
  const C2GSettings d;
  return {{"step_cells", d.step_cells, 0.05, 4, false, "descent step, in C-map cells"},
          {"max_step_cells", d.max_step_cells, 0.1, 64, false, "longest step where the value keeps falling"},
          {"join_cells", d.join_cells, 0, 64, false, "the goal is joined by a checked segment from this close"},
          {"stall_steps", static_cast<double>(d.stall_steps), 1, 1e4, true, "steps without progress: a local minimum"},
          {"boundary_steps", static_cast<double>(d.boundary_steps), 0, 1e4, true,
           "2-D: steps along an obstacle to leave a local minimum beside it (0: none)"},
          {"budget_tours", d.budget_tours, 0.1, 1e3, false, "step budget, in tours of the joint ranges"},
          {"repair_after_checks", static_cast<double>(d.repair_after_checks), 0, 1e5, true,
           "c2g: candidate steps checked before the A* repair takes over (0: never; c2g-raw: never)"},
          {"lazy_descent", d.lazy_descent ? 1.0 : 0.0, 0, 1, true,
           "c2g: first a descent tested on the C-map, its path certified at the goal (1/0)"},
          {"sampling_fallback", d.sampling_fallback ? 1.0 : 0.0, 0, 1, true, "RRT-Connect where A* finds no path"},
          {"max_lazy_rounds", static_cast<double>(d.repair.max_lazy_rounds), 1, 1e5, true, "of the A* repair"}};
}
C2GSettings c2g_of(const PlannerSettings& s) {
  C2GSettings c;
  c.step_cells = value(s, "step_cells", c.step_cells);
  c.max_step_cells = value(s, "max_step_cells", c.max_step_cells);
  c.join_cells = value(s, "join_cells", c.join_cells);
  c.stall_steps = static_cast<int>(value(s, "stall_steps", c.stall_steps));
  c.boundary_steps = static_cast<int>(value(s, "boundary_steps", c.boundary_steps));
  c.budget_tours = value(s, "budget_tours", c.budget_tours);
  c.repair_after_checks = static_cast<int>(value(s, "repair_after_checks", c.repair_after_checks));
  c.lazy_descent = value(s, "lazy_descent", c.lazy_descent ? 1 : 0) != 0;
  c.sampling_fallback = value(s, "sampling_fallback", c.sampling_fallback ? 1 : 0) != 0;
  c.repair = grid_of(s);
  return c;
}

}  // namespace

const std::vector<PlannerInfo>& planner_table() {
  using S = const PlannerSettings&;
  using N = const std::string&;
  static const std::vector<PlannerInfo> table = {
      {"c2g",
       "learned cost-to-go descent (lazy on the C-map, then certified), repaired by A* (then RRT-Connect) where it "
       "stalls, shortcut",
       true, c2g_settings(), [](N n, const LearnedContext* l, S s) { return make_c2g_planner(n, l, true, c2g_of(s)); }},
      {"c2g-raw", "gradient following alone (every step checked); no_solution where it stalls", true, c2g_settings(),
       [](N n, const LearnedContext* l, S s) { return make_c2g_planner(n, l, false, c2g_of(s)); }},
      {"dijkstra", "full grid cost-to-go from the goal on the C-map, lazy edge checks", false, grid_settings(),
       [](N n, const LearnedContext*, S s) { return make_grid_planner(n, GridSearch::kDijkstra, grid_of(s)); }},
      {"astar", "grid A* on the C-map, lazy edge checks, shortcut", false, grid_settings(),
       [](N n, const LearnedContext*, S s) { return make_grid_planner(n, GridSearch::kAStar, grid_of(s)); }},
      {"astar-lazy", "grid A* with collision checks during the search (no C-map), the paper's A* baseline", false,
       grid_settings(),
       [](N n, const LearnedContext*, S s) { return make_grid_planner(n, GridSearch::kAStarLazy, grid_of(s)); }},
      {"rrt", "OMPL RRT with the product's checker and OMPL's simplifier", false, sampling_settings(),
       [](N n, const LearnedContext*, S s) { return make_ompl_planner(n, SamplingPlanner::kRRT, sampling_of(s)); }},
      {"rrtconnect", "OMPL RRT-Connect with the product's checker and OMPL's simplifier", false, sampling_settings(),
       [](N n, const LearnedContext*, S s) {
         return make_ompl_planner(n, SamplingPlanner::kRRTConnect, sampling_of(s));
       }},
  };
  return table;
}

const PlannerInfo* find_planner(const std::string& name) {
  for (const auto& p : planner_table())
    if (p.name == name) return &p;
  return nullptr;
}

void check_settings(const std::string& name, const PlannerSettings& settings) {
  const PlannerInfo* p = find_planner(name);
  if (!p) return;  // an unknown planner is refused by name elsewhere
  for (const auto& kv : settings) {
    const std::string& key = kv.first;  // not a structured binding: clang 14 cannot capture one in the lambda
    const double v = kv.second;
    auto it = std::find_if(p->settings.begin(), p->settings.end(), [&](const SettingInfo& s) { return s.name == key; });
    if (it == p->settings.end()) {
      std::string known;
      for (const auto& s : p->settings) known += (known.empty() ? "" : ", ") + s.name;
      throw InputError("planner " + name + " has no setting '" + key + "' (its settings: " + known + ")");
    }
    std::ostringstream range;
    range << "[" << it->min << ", " << it->max << "]";
    if (!(v >= it->min && v <= it->max) || (it->whole && v != std::floor(v)))
      throw InputError("setting " + key + " of planner " + name + " must be " + (it->whole ? "a whole number " : "") +
                       "in " + range.str() + ", got " + std::to_string(v));
  }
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
  const PlannerInfo* p = find_planner(name);
  return p && p->needs_model;
}

std::unique_ptr<Planner> make_planner(const std::string& name, const LearnedContext* learned,
                                      const PlannerSettings& settings) {
  const PlannerInfo* p = find_planner(name);
  if (!p) return nullptr;
  check_settings(name, settings);
  return p->make(p->name, learned, settings);
}

}  // namespace c2g
