#pragma once
// A robot in one workspace, with everything derived from it that planners share: the exact collision checker,
// the C-map and its connected components, and (when a model is attached) the learned cost-to-go encoding.
// PlanningScene::plan() is the one entry point of the tool, the service and the benchmarks. All methods are safe to
// call from several threads at once (the lazily built parts are guarded; the checker and the model are read-only).
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "c2g/cmap/cmap.hpp"
#include "c2g/cmap/collision_checker.hpp"
#include "c2g/common/status.hpp"
#include "c2g/planning/planner.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/workspace/workspace.hpp"

namespace c2g {

class LearnedModel;  // learning/learned_model.hpp
class WorkspaceEncoding;
class C2GFunction;

struct PlanRequest {
  Config start, goal;
  std::string planner = "astar";
  PlanOptions options;
};

struct PlanResult {
  Status status = Status::kInternalError;
  std::string message;
  std::string planner;
  Path trajectory;
  double length = 0;
  bool verified = false;
  bool repaired = false;
  std::map<std::string, double> time_ms;  // "total" and phases
};

class PlanningScene {
 public:
  PlanningScene(std::shared_ptr<const RobotModel> robot, Workspace ws);

  const RobotModel& robot() const { return *robot_; }
  std::shared_ptr<const RobotModel> robot_ptr() const { return robot_; }
  const Workspace& workspace() const { return ws_; }
  const CollisionChecker& checker() const { return *checker_; }
  // Built on first use (fast builder), then cached. Thread-safe.
  const CMap& cmap();
  const std::vector<int>& components();
  // Attaches a learned model; the workspace encoding is computed on first use and cached.
  void set_model(std::shared_ptr<const LearnedModel> model);
  std::shared_ptr<const LearnedModel> model() const;
  std::shared_ptr<const WorkspaceEncoding> encoding();
  // The generated cost-to-go for a goal (needs a model); the last few goals are cached.
  std::shared_ptr<const C2GFunction> c2g_function(const Config& goal);

  // Validates the query (joint count, NaN, limits, collisions, reachability), runs the planner, verifies
  // the path with FCL and fills the result. Never throws; every failure is a status with a message.
  PlanResult plan(const PlanRequest& req);

  // Nearest free C-map cell to q whose straight segment from q is collision-free; -1 if none nearby.
  long snap_to_free_cell(const Config& q);
  std::size_t memory_bytes();

 private:
  PlanResult plan_checked(const PlanRequest& req);  // plan() without the catch-all and total time
  std::shared_ptr<const RobotModel> robot_;
  Workspace ws_;
  std::unique_ptr<CollisionChecker> checker_;
  std::mutex mu_;
  bool have_cmap_ = false;
  CMap cmap_;
  std::vector<int> components_;
  std::shared_ptr<const LearnedModel> model_;
  std::shared_ptr<const WorkspaceEncoding> encoding_;
  std::vector<std::pair<Config, std::shared_ptr<const C2GFunction>>> functions_;  // most recent first
};

// Creates the planner of that name, or nullptr for an unknown name.
std::unique_ptr<Planner> make_planner(const std::string& name);

}  // namespace c2g
