#include "c2g/learning/learned_context.hpp"

#include <algorithm>
#include <cstring>

#include "c2g/common/status.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/planning/planner.hpp"
#include "c2g/planning/planning_scene.hpp"

namespace c2g {

LearnedContext::LearnedContext(std::shared_ptr<const PlanningScene> scene, std::shared_ptr<const LearnedModel> model)
    : scene_(std::move(scene)), model_(std::move(model)) {
  if (!scene_ || !model_) throw InputError("a learned context needs a scene and a model");
}

std::shared_ptr<const WorkspaceEncoding> LearnedContext::encoding_locked(const Termination& stop) const {
  if (!encoding_) encoding_ = model_->encode(scene_->cmap(), stop);
  return encoding_;
}

std::shared_ptr<const WorkspaceEncoding> LearnedContext::encoding(const Termination& stop) const {
  std::lock_guard<std::mutex> lock(mu_);
  return encoding_locked(stop);
}

namespace {
// The goal's numbers as bytes, -0.0 as 0.0 (the two are one goal).
std::string key_of(const Config& goal) {
  std::string key(sizeof(double) * static_cast<std::size_t>(goal.size()), '\0');
  for (Eigen::Index j = 0; j < goal.size(); ++j) {
    const double v = goal[j] + 0.0;
    std::memcpy(&key[sizeof(double) * static_cast<std::size_t>(j)], &v, sizeof v);
  }
  return key;
}
}  // namespace

std::shared_ptr<const C2GFunction> LearnedContext::find_locked(const Config& goal) const {
  const auto it = index_.find(key_of(goal));
  if (it == index_.end()) return nullptr;
  functions_.splice(functions_.begin(), functions_, it->second);
  return it->second->fn;
}

void LearnedContext::insert_locked(const Config& goal, std::shared_ptr<const C2GFunction> fn) const {
  std::string key = key_of(goal);
  if (index_.count(key)) return;
  const std::size_t bytes = fn->own_bytes();
  functions_.push_front({key, std::move(fn), bytes});
  index_.emplace(std::move(key), functions_.begin());
  function_bytes_ += bytes;
}

void LearnedContext::trim_locked(std::size_t at_least) const {
  while (functions_.size() > at_least && function_bytes_ > kGoalBytes) {
    function_bytes_ -= functions_.back().bytes;
    index_.erase(functions_.back().key);
    functions_.pop_back();
  }
}

std::shared_ptr<const C2GFunction> LearnedContext::function(const Config& goal) const {
  return function(goal, Termination());
}

std::shared_ptr<const C2GFunction> LearnedContext::function(const Config& goal, const Termination& stop) const {
  std::lock_guard<std::mutex> lock(mu_);
  const auto enc = encoding_locked(stop);
  if (!enc) return nullptr;
  if (auto hit = find_locked(goal)) return hit;
  auto fn = model_->function(*enc, goal);
  insert_locked(goal, fn);
  trim_locked(kMinGoals);
  return fn;
}

void LearnedContext::prefetch(const std::vector<Config>& goals, const Termination& stop) const {
  if (goals.empty()) return;
  std::lock_guard<std::mutex> lock(mu_);
  const auto enc = encoding_locked(stop);
  if (!enc) return;
  std::vector<Config> missing;
  for (const auto& g : goals)
    if (!find_locked(g)) missing.push_back(g);
  const auto fns = model_->functions(*enc, missing);
  for (std::size_t k = 0; k < fns.size(); ++k) insert_locked(missing[k], fns[k]);
  trim_locked(std::max(kMinGoals, goals.size()));
}

std::size_t LearnedContext::memory_bytes() const {
  std::lock_guard<std::mutex> lock(mu_);
  return (encoding_ ? encoding_->memory_bytes() : 0) + function_bytes_;
}

}  // namespace c2g
