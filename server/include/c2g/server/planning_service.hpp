#pragma once
// The planning service without DDS: load / plan / cmap / drop on engine types, over a registry of workspaces
// (content-derived ids, single-flight loads, an LRU cache bounded in bytes), robots and learned models. The DDS
// adapter (server.hpp) turns requests into these calls; tests call them directly. Thread-safe.
#include <atomic>
#include <cstddef>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "c2g/cmap/cmap.hpp"
#include "c2g/common/status.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/protocol/types.hpp"
#include "c2g/server/workspace_cache.hpp"

namespace c2g {
class CMapTables;
class LearnedModel;
class RobotModel;
}  // namespace c2g

namespace c2g::server {

struct ServiceOptions {
  std::size_t cache_bytes = 512u << 20;  // bound of everything workspaces cost (workspace_cache.hpp)
  // "" = the shipped folders, found by the rule every command uses (robot_files.hpp: $C2G_MODELS_DIR, else beside
  // the binary), so that a server started from any folder has the shipped robots and models.
  std::string robots_dir;  // robots a load may name: <robots_dir>/<name>.yaml ("" = <shipped>/robots)
  std::string models_dir;  // learned models: <models_dir>/<robot name>/, else <models_dir>/joints-<N> ("" = <shipped>)
  bool allow_paths = false;             // loads may name a server file under path_roots (path_policy.hpp)
  std::vector<std::string> path_roots;  // the folders such loads may read from
  std::string default_planner = kDefaultPlanner;
  // Per planner, settings over its defaults for every request (a request's own win): YAML planner_settings.
  std::map<std::string, PlannerSettings> planner_settings;  // for requests that name none
  double default_timeout_s = kDefaultTimeoutS;              // planner budget when the request gives none
  double max_timeout_s = 60.0;  // bound of a request's time from arrival, all its goals together
};

struct LoadOutcome {
  Status status = Status::kInternalError;
  std::string message;
  std::string workspace_id;  // set as soon as the upload is read, also when the load then fails
  bool cache_hit = false;    // already loaded (or loaded by a concurrent request for the same workspace)
  double load_ms = 0;
};

// A start and one or more goals on a loaded workspace (each goal is one PlanningScene::plan call).
struct GoalsQuery {
  std::string workspace_id;
  Config start;
  std::vector<Config> goals;  // one result each, same order
  std::string planner;        // "" = ServiceOptions::default_planner
  double timeout_s = 0;       // per goal; 0 = default_timeout_s; bounded by max_timeout_s
  bool smooth = true;
  unsigned seed = 1;
  bool timing = false;  // also time each verified path
  TimingOptions timing_options;
  PlannerSettings settings;  // over the server's (ServiceOptions::planner_settings) and the planner's defaults
};

struct PlanOutcome {
  Status status = Status::kInternalError;  // ok when every goal was planned, else the first failing goal's status
  std::string message;
  bool cache_hit = false;
  std::vector<PlanResult> results;
};

// A plan request checked and bound to its workspace (kept alive while the request runs): planned range by range,
// disjoint ranges possibly on several threads at once (a multi-goal request split into fairly queued chunks,
// plan_chunks.hpp), then summarised by finish_plan().
struct PlanBatch {
  std::shared_ptr<CachedWorkspace> entry;
  PlanRequest request;  // start, planner and options; the goal is set per goal
  std::vector<Config> goals;
  std::vector<PlanResult> results;  // one per goal
};

struct CMapOutcome {
  Status status = Status::kInternalError;
  std::string message;
  CMap cmap;  // the centre-state C-map
};

class PlanningService {
 public:
  // `name` identifies this service in messages (the server id).
  PlanningService(ServiceOptions opt, std::string name);
  ~PlanningService();
  PlanningService(const PlanningService&) = delete;
  PlanningService& operator=(const PlanningService&) = delete;

  // Reads the robot and the workspace, derives the workspace id (c2g/protocol/content_hash.hpp) and builds the
  // scene and its C-map once; concurrent loads of one workspace wait for the first.
  LoadOutcome load(const WorkspaceUpload& up);
  // Plans every goal here: prepare_plan, plan_goals over all goals, finish_plan.
  PlanOutcome plan(const GoalsQuery& q);
  // The request's checks and its workspace: null with *refused filled (bad request, unknown workspace) when it
  // cannot be planned.
  std::shared_ptr<PlanBatch> prepare_plan(const GoalsQuery& q, PlanOutcome* refused);
  // Goals [begin, end) of the batch (refused "shutting down" once shutdown() was called).
  void plan_goals(PlanBatch& b, std::size_t begin, std::size_t end);
  // Goals [begin, end) answered "shutting down" without planning (work cancelled at shutdown).
  void refuse_goals(PlanBatch& b, std::size_t begin, std::size_t end);
  // The outcome: ok when every goal was planned, else the first failing goal's status and a summary.
  PlanOutcome finish_plan(PlanBatch& b);
  CMapOutcome cmap(const std::string& workspace_id);
  // kOk, or kUnknownWorkspace when it was not loaded.
  Status drop(const std::string& workspace_id);

  // Raises the planners' cancel flag: running plans stop with kTimeout, and plan() answers the goals it has not
  // started with kInternalError ("shutting down"). Irreversible.
  void shutdown();

  CacheStats cache_stats() const;
  std::vector<std::string> robot_names() const;  // <robots_dir>/*.yaml, sorted
  std::string robot_list() const;                // the same, comma-separated
  const ServiceOptions& options() const { return opt_; }

 private:
  // Goals [begin, end) answered `status` without planning (shutdown, or the request's max_timeout_s passed).
  void answer_unplanned(PlanBatch& b, std::size_t begin, std::size_t end, Status status, const std::string& message);
  std::string request_budget() const;  // "the request's budget, max_timeout_s = ..." for messages
  struct Loaded;
  std::string robot_text(const std::string& name);
  std::string own_robot_name(const std::string& text);
  // own_robot_name(), for an upload with files: ours only when the files are our copies of that robot's files.
  std::string own_robot_name(const std::string& text, const std::vector<RobotFile>& files);
  std::shared_ptr<const LearnedModel> model_for(const std::string& robot_name, const RobotModel& robot);
  LoadOutcome build(const std::string& id, const std::string& robot_name, const std::string& text,
                    const std::vector<RobotFile>& files, const std::vector<uint8_t>& bytes,
                    const WorkspaceParams& canon, const std::string& name, std::shared_ptr<CachedWorkspace>* entry);
  std::shared_ptr<CachedWorkspace> lookup(const std::string& id, Status* status, std::string* message);

  const ServiceOptions opt_;
  const std::string name_;
  WorkspaceCache cache_;
  // The fast C-map builder's tables, shared by the scenes of one robot and grid geometry; at most half the cache
  // bound, and counted in it.
  std::shared_ptr<CMapTables> tables_;
  std::atomic<bool> shutting_down_{false};

  // Loads in flight by workspace id: later uploads of the same workspace wait for the first one's outcome.
  std::mutex loading_mu_;
  std::map<std::string, std::shared_future<std::shared_ptr<Loaded>>> loading_;

  std::mutex robots_mu_;  // robot_texts_
  std::mutex models_mu_;  // models_ (a model load takes 0.1 s: robot lookups do not wait for it)
  std::map<std::string, std::string> robot_texts_;
  std::map<std::string, std::shared_ptr<const LearnedModel>> models_;  // by folder and robot; null = none or failed
};

}  // namespace c2g::server
