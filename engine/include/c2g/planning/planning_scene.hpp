#pragma once
// A robot in one workspace, with everything derived from it that planners share: the collision checker, the C-map and
// its connected components, the proof of disconnection behind `unreachable`, and (when a model is attached) the
// learned cost-to-go encoding. PlanningScene::plan() is the one entry point of the tool, the service and the
// benchmarks. Planners see it as const: the lazily built parts are guarded by a mutex, the checker and the model are
// read-only, so every method is safe to call from several threads at once.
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

class PlanningScene {
 public:
  PlanningScene(std::shared_ptr<const RobotModel> robot, Workspace ws);

  const RobotModel& robot() const { return *robot_; }
  std::shared_ptr<const RobotModel> robot_ptr() const { return robot_; }
  const Workspace& workspace() const { return ws_; }
  const CollisionChecker& checker() const { return *checker_; }
  // Built on first use (fast builder), then cached.
  const CMap& cmap() const;
  const std::vector<int>& components() const;
  // Components of the cells in which the robot is not proven to collide everywhere (CollisionChecker::
  // collides_throughout): a motion can only cross cells that are not proven blocked, so start and goal in different
  // components here means no motion exists. Built on first use.
  const std::vector<int>& proven_components() const;
  // Attaches a learned model; the workspace encoding is computed on first use and cached.
  void set_model(std::shared_ptr<const LearnedModel> model);
  std::shared_ptr<const LearnedModel> model() const;
  std::shared_ptr<const WorkspaceEncoding> encoding() const;
  // The generated cost-to-go for a goal (needs a model); recent goals are cached.
  std::shared_ptr<const C2GFunction> c2g_function(const Config& goal) const;
  // Generates the functions of many goals in one batch (one matrix product) into the cache.
  void prefetch_goals(const std::vector<Config>& goals) const;

  // Validates the query (joint count, NaN, limits, collisions, reachability), runs the planner, verifies
  // the path and fills the result. Never throws; every failure is a status with a message.
  PlanResult plan(const PlanRequest& req) const;
  // The same with a planner of the caller's (req.planner is ignored).
  PlanResult plan_with(Planner& planner, const PlanRequest& req) const;

  // Nearest free C-map cell to q whose straight segment from q is collision-free; -1 if none nearby.
  long snap_to_free_cell(const Config& q) const;
  std::size_t memory_bytes() const;

 private:
  PlanResult plan_checked(Planner& planner, const PlanRequest& req, const Termination& stop) const;
  void build_cmap_locked() const;
  std::shared_ptr<const WorkspaceEncoding> encoding_locked() const;
  // Goal cache (mu_ held): index of a cached goal or -1; drop the oldest beyond the byte bound, keeping at_least.
  long find_goal_locked(const Config& goal) const;
  void trim_goal_cache_locked(std::size_t at_least) const;
  std::shared_ptr<const RobotModel> robot_;
  Workspace ws_;
  std::unique_ptr<CollisionChecker> checker_;
  mutable std::mutex mu_;
  mutable bool have_cmap_ = false, have_proof_ = false;
  mutable CMap cmap_;
  mutable std::vector<int> components_, proven_;
  std::shared_ptr<const LearnedModel> model_;
  mutable std::shared_ptr<const WorkspaceEncoding> encoding_;
  mutable std::vector<std::pair<Config, std::shared_ptr<const C2GFunction>>> functions_;  // most recent first
};

}  // namespace c2g
