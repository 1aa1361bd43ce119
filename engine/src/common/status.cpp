#include "c2g/common/status.hpp"

namespace c2g {

namespace {
struct Name {
  Status status;
  const char* name;
};
constexpr Name kNames[] = {
    {Status::kOk, "ok"},
    {Status::kStartInCollision, "start_in_collision"},
    {Status::kGoalInCollision, "goal_in_collision"},
    {Status::kOutOfLimits, "out_of_limits"},
    {Status::kUnreachable, "unreachable"},
    {Status::kNoSolution, "no_solution"},
    {Status::kBadRequest, "bad_request"},
    {Status::kUnknownWorkspace, "unknown_workspace"},
    {Status::kTimeout, "timeout"},
    {Status::kInternalError, "internal_error"},
    {Status::kBusy, "busy"},
};
}  // namespace

const char* to_string(Status s) {
  for (const auto& n : kNames)
    if (n.status == s) return n.name;
  return "internal_error";
}

bool status_from_string(const std::string& name, Status* out) {
  for (const auto& n : kNames) {
    if (name == n.name) {
      *out = n.status;
      return true;
    }
  }
  return false;
}

}  // namespace c2g
