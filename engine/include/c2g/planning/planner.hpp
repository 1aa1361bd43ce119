#pragma once
// The planner interface. A planner gets a scene (robot, workspace checker, C-map) and a validated query; it
// returns a path from start to goal. Verification and the status checks around it live in PlanningScene.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "c2g/common/status.hpp"
#include "c2g/common/types.hpp"

namespace c2g {

class PlanningScene;

struct PlanOptions {
  double timeout_s = 5.0;  // wall-clock budget of sampling planners
  bool smooth = true;      // verified shortcutting of grid paths
  unsigned seed = 1;       // sampling planners
};

struct PlannerOutput {
  Status status = Status::kNoSolution;
  std::string message;
  Path path;  // start ... goal (exact)
  bool repaired = false;
  bool verified = false;                  // the planner checked every segment with the scene's checker itself
  std::map<std::string, double> time_ms;  // planner-specific phases
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual PlannerOutput plan(PlanningScene& scene, const Config& start, const Config& goal, const PlanOptions& opt) = 0;
};

// Registered planner names (contract): c2g, c2g-raw, dijkstra, astar, astar-lazy, rrt, rrtconnect.
std::vector<std::string> planner_names();

}  // namespace c2g
