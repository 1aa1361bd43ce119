#pragma once
// The planner seam, after OMPL and MoveIt: a planner receives the scene (robot, checker, C-map; read-only), one
// validated query, its own settings (fixed at construction) and a termination condition that every planner honours,
// and returns the engine's one result type. Status checks around it and verification live in PlanningScene.
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "c2g/common/status.hpp"
#include "c2g/common/types.hpp"
#include "c2g/params/plan_result.hpp"
#include "c2g/trajectory/time_parameterization.hpp"

namespace c2g {

class PlanningScene;
class LearnedContext;  // learning/learned_context.hpp: the learned planners' state for one scene

// The defaults of a plan, for every caller (CLI, Python, service). A* by default: it needs no trained model, so it
// answers for every robot (the learned planners need a model of the robot's joint count), and it is deterministic.
constexpr const char* kDefaultPlanner = "astar";
constexpr double kDefaultTimeoutS = 5.0;

struct PlanOptions {
  double timeout_s = kDefaultTimeoutS;  // wall-clock budget of the whole call; every planner stops at it with `timeout`
  bool timing = false;                  // also time the verified path (trajectory/verified_timing.hpp)
  TimingOptions timing_options;
  bool smooth = true;  // verified shortcutting of grid and c2g paths
  unsigned seed = 1;   // seeds every random step (OMPL planners, samplers, simplifier); 0: random each call
  const std::atomic<bool>* cancel = nullptr;  // raised by the owner (service shutdown): stop with `timeout`
  // An absolute stop shared by several calls (a service request's whole budget over all its goals): the call stops
  // at the earlier of this and `timeout_s` from its start.
  std::chrono::steady_clock::time_point stop_by = std::chrono::steady_clock::time_point::max();
};

// The steady-clock time `seconds` from now; time_point::max() (never) beyond 1e6 s or for a non-number, where the
// conversion would overflow.
inline std::chrono::steady_clock::time_point steady_after(double seconds) {
  if (!(seconds < 1e6)) return std::chrono::steady_clock::time_point::max();
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
}

// When a planner must stop: the call's deadline (timeout_s, stop_by) or its owner's cancel flag (OMPL's termination
// condition).
class Termination {
 public:
  Termination() = default;  // never
  explicit Termination(const PlanOptions& opt);
  bool operator()() const {
    return (cancel_ && cancel_->load(std::memory_order_relaxed)) || std::chrono::steady_clock::now() >= deadline_;
  }
  double seconds_left() const;
  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }
  // Why a stop fired, for messages: "cancelled" or "deadline reached".
  const char* reason() const { return cancelled() ? "cancelled" : "deadline reached"; }

 private:
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
  const std::atomic<bool>* cancel_ = nullptr;
};

// The outcome of one plan: the result type the engine shares with the protocol (c2g/params/plan_result.hpp), with
// Eigen arrays; the tool's JSON, the wire result and the Python result are made from it (docs/contract.md).
using PlanResult = BasicPlanResult<Path, SampleRows>;

struct PlanQuery {
  const Config& start;
  const Config& goal;
  const PlanOptions& options;
  const Termination& stop;
};

class Planner {
 public:
  // The name is the planner table's (make_planner passes it), so that it is written once.
  explicit Planner(std::string name) : name_(std::move(name)) {}
  virtual ~Planner() = default;
  const std::string& name() const { return name_; }
  virtual PlanResult plan(const PlanningScene& scene, const PlanQuery& query) = 0;

 private:
  std::string name_;
};

// The one list of planners: the help text, the server's status, the docs and make_planner read it.
// A planner's settings by name (docs/contract.md, "Planner names and settings"): what a request or a server's
// configuration may set; everything not named keeps its default.
using PlannerSettings = std::map<std::string, double>;

// One setting of a planner: its default (the settings struct's), its range, whether it is a whole number (flags are
// 0 or 1).
struct SettingInfo {
  std::string name;
  double default_value, min, max;
  bool whole;
  std::string summary;
};

struct PlannerInfo {
  std::string name;
  std::string summary;
  bool needs_model;  // a learned planner: needs the trained model of the robot's joint count
  std::vector<SettingInfo> settings;
  // Makes the planner named `name` (this row's) with `settings` (checked by check_settings first).
  std::function<std::unique_ptr<Planner>(const std::string& name, const LearnedContext*, const PlannerSettings&)> make;
};
const std::vector<PlannerInfo>& planner_table();
std::vector<std::string> planner_names();
// "c2g | c2g-raw | ..." (help texts).
std::string planner_list(const char* separator = " | ");
// Whether the planner of that name needs a trained model (false for an unknown name).
bool planner_needs_model(const std::string& name);
// The table's row of that name, nullptr for an unknown name.
const PlannerInfo* find_planner(const std::string& name);
// Throws InputError naming the first setting that `name` does not have or whose value is out of its range.
void check_settings(const std::string& name, const PlannerSettings& settings);
// Creates the planner of that name with `settings` over its defaults (checked: throws InputError), or nullptr for
// an unknown name. The learned planners use `learned` (the context of the scene they will plan on, which must
// outlive them); the others ignore it.
std::unique_ptr<Planner> make_planner(const std::string& name, const LearnedContext* learned = nullptr,
                                      const PlannerSettings& settings = {});

}  // namespace c2g
