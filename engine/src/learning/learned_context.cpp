#include "c2g/learning/learned_context.hpp"

#include <algorithm>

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

long LearnedContext::find_locked(const Config& goal) const {
  for (std::size_t i = 0; i < functions_.size(); ++i)
    if (functions_[i].first.size() == goal.size() && functions_[i].first == goal) return static_cast<long>(i);
  return -1;
}

void LearnedContext::trim_locked(std::size_t at_least) const {
  std::size_t bytes = 0, keep = 0;
  while (keep < functions_.size() && (keep < at_least || bytes + functions_[keep].second->own_bytes() <= kGoalBytes))
    bytes += functions_[keep++].second->own_bytes();
  functions_.resize(keep);
}

std::shared_ptr<const C2GFunction> LearnedContext::function(const Config& goal) const {
  return function(goal, Termination());
}

std::shared_ptr<const C2GFunction> LearnedContext::function(const Config& goal, const Termination& stop) const {
  std::lock_guard<std::mutex> lock(mu_);
  const auto enc = encoding_locked(stop);
  if (!enc) return nullptr;
  if (const long i = find_locked(goal); i >= 0) {
    auto hit = functions_[static_cast<std::size_t>(i)];
    functions_.erase(functions_.begin() + i);
    functions_.insert(functions_.begin(), hit);
    return hit.second;
  }
  auto fn = model_->function(*enc, goal);
  functions_.insert(functions_.begin(), {goal, fn});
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
    if (find_locked(g) < 0) missing.push_back(g);
  const auto fns = model_->functions(*enc, missing);
  for (std::size_t k = 0; k < fns.size(); ++k) functions_.insert(functions_.begin(), {missing[k], fns[k]});
  trim_locked(std::max(kMinGoals, goals.size()));
}

std::size_t LearnedContext::memory_bytes() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::size_t bytes = encoding_ ? encoding_->memory_bytes() : 0;
  for (const auto& f : functions_) bytes += f.second->own_bytes();
  return bytes;
}

}  // namespace c2g
