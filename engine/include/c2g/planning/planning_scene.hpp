#pragma once
// A robot in one workspace, with everything derived from it that planners share: the collision checker, the C-map and
// its connected components, and the proof of disconnection behind `unreachable`. PlanningScene::plan() is the one
// entry point of the tool, the service and the benchmarks. Planners see it as const: the lazily built parts are
// guarded by a mutex and the checker is read-only, so every method is safe to call from several threads at once.
// Planner state of its own (the learned planner's encoding and goal cache: learning/learned_context.hpp) lives
// beside the scene, with whoever holds it, and is handed to plan().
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

class CMapTables;        // cmap/cmap_builder.hpp
struct PlacedWorkspace;  // workspace/workspace_source.hpp

struct PlanRequest {
  Config start, goal;
  std::string planner = kDefaultPlanner;
  PlannerSettings settings;  // over the planner's defaults (planner_table()); a bad one is bad_request
  PlanOptions options;
};

class PlanningScene {
 public:
  // `tables` (shared by the scenes of one owner) keeps the fast C-map builder's tables; without it the table comes
  // from the disk cache or is built for this scene.
  PlanningScene(std::shared_ptr<const RobotModel> robot, Workspace ws, std::shared_ptr<CMapTables> tables = nullptr);
  explicit PlanningScene(PlacedWorkspace placed, std::shared_ptr<CMapTables> tables = nullptr);

  const RobotModel& robot() const { return *robot_; }
  std::shared_ptr<const RobotModel> robot_ptr() const { return robot_; }
  const Workspace& workspace() const { return ws_; }
  const CollisionChecker& checker() const { return *checker_; }
  // Built on first use (fast builder), then cached.
  const CMap& cmap() const;
  const std::vector<int>& components() const;
  // Builds the C-map and its components now unless they are; false when `stop` fired first (nothing is kept then).
  // plan() calls it within the request's deadline.
  bool prepare(const StopCheck& stop) const;
  // Components of the cells in which the robot is not proven to collide everywhere (CollisionChecker::
  // collides_throughout): a motion can only cross cells that are not proven blocked, so start and goal in different
  // components here means no motion exists. Built on first use; nullptr when `stop` fired first.
  const std::vector<int>* proven_components(const StopCheck& stop = {}) const;

  // Validates the query (joint count, NaN, limits, collisions, reachability), runs the planner, verifies
  // the path and fills the result. Never throws; every failure is a status with a message. `learned` is the
  // learned planners' context for this scene (null: c2g and c2g-raw answer bad_request, no model).
  PlanResult plan(const PlanRequest& req, const LearnedContext* learned = nullptr) const;
  // The same with a planner of the caller's (req.planner is ignored).
  PlanResult plan_with(Planner& planner, const PlanRequest& req) const;

  // Nearest free C-map cell to q whose straight segment from q is collision-free; -1 if none nearby.
  long snap_to_free_cell(const Config& q) const;
  // Bytes held: workspace grid, C-map, components, checker (FCL boxes, distance fields as built so far).
  std::size_t memory_bytes() const;

 private:
  PlanResult plan_checked(Planner& planner, const PlanRequest& req, const Termination& stop) const;
  bool build_cmap_locked(const StopCheck& stop) const;
  std::shared_ptr<const RobotModel> robot_;
  Workspace ws_;
  std::unique_ptr<CollisionChecker> checker_;
  std::shared_ptr<CMapTables> tables_;
  mutable std::mutex mu_;
  mutable bool have_cmap_ = false, have_proof_ = false;
  mutable CMap cmap_;
  mutable std::vector<int> components_, proven_;
};

}  // namespace c2g
