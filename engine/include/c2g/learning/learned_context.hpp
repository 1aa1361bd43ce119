#pragma once
// The learned planners' state for one scene: the model, the scene's workspace encoding (computed on first use) and
// the generated cost-to-go functions of recent goals, bounded in bytes. It lives beside the scene, with whoever holds
// the scene (the service's workspace entry, the tool, the Python Scene), and is handed to PlanningScene::plan(); the
// scene itself stays a view of the workspace. Thread-safe: every method may be called from several threads at once.
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "c2g/common/types.hpp"

namespace c2g {

class C2GFunction;
class LearnedModel;
class PlanningScene;
class Termination;
class WorkspaceEncoding;

class LearnedContext {
 public:
  // Goal functions kept: at least kMinGoals, more while they fit in kGoalBytes (a first-layer goal costs 2.5 kB, a
  // fully generated one 135 kB).
  static constexpr std::size_t kMinGoals = 16, kGoalBytes = 4u << 20;

  LearnedContext(std::shared_ptr<const PlanningScene> scene, std::shared_ptr<const LearnedModel> model);
  LearnedContext(const LearnedContext&) = delete;
  LearnedContext& operator=(const LearnedContext&) = delete;

  const PlanningScene& scene() const { return *scene_; }
  const LearnedModel& model() const { return *model_; }
  // The workspace's encoding, computed on first use; nullptr when `stop` fired before it was done (nothing is
  // cached then, and the next call starts it again).
  std::shared_ptr<const WorkspaceEncoding> encoding(const Termination& stop) const;
  // The generated cost-to-go for a goal; recent goals are cached. nullptr when `stop` fired during the encoding.
  std::shared_ptr<const C2GFunction> function(const Config& goal, const Termination& stop) const;
  std::shared_ptr<const C2GFunction> function(const Config& goal) const;  // never stops
  // Generates the functions of many goals in one batch (one matrix product) into the cache (a multi-goal request).
  void prefetch(const std::vector<Config>& goals, const Termination& stop) const;
  // Bytes held: the encoding and the cached goal functions.
  std::size_t memory_bytes() const;

 private:
  // A cached goal function: the goal's bytes (its key), the function and its size.
  struct Entry {
    std::string key;
    std::shared_ptr<const C2GFunction> fn;
    std::size_t bytes;
  };
  using Lru = std::list<Entry>;

  std::shared_ptr<const WorkspaceEncoding> encoding_locked(const Termination& stop) const;
  // The cached function of `goal`, made the most recent; nullptr when none.
  std::shared_ptr<const C2GFunction> find_locked(const Config& goal) const;
  void insert_locked(const Config& goal, std::shared_ptr<const C2GFunction> fn) const;
  // Drops the oldest goals beyond the byte bound, keeping at least `at_least`.
  void trim_locked(std::size_t at_least) const;

  const std::shared_ptr<const PlanningScene> scene_;
  const std::shared_ptr<const LearnedModel> model_;
  mutable std::mutex mu_;
  mutable std::shared_ptr<const WorkspaceEncoding> encoding_;
  // The goal functions, most recent first, found by key in constant time (a server sees thousands of goals).
  mutable Lru functions_;
  mutable std::unordered_map<std::string, Lru::iterator> index_;
  mutable std::size_t function_bytes_ = 0;
};

}  // namespace c2g
