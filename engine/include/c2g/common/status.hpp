#pragma once
// Outcome of a planning call. The names are the contract of docs/contract.md (CLI JSON and wire enum).
#include <stdexcept>
#include <string>

namespace c2g {

enum class Status {
  kOk = 0,
  kStartInCollision,
  kGoalInCollision,
  kOutOfLimits,
  kUnreachable,
  kNoSolution,
  kBadRequest,
  kUnknownWorkspace,
  kTimeout,
  kInternalError,
  kBusy,  // service only: the server's queue was full and the request was not run
};

// "ok", "start_in_collision", ... as in the contract.
const char* to_string(Status s);
// Inverse of to_string; returns false for an unknown name.
bool status_from_string(const std::string& name, Status* out);

// Thrown at the edges (file loading, argument parsing) and turned into a Status by callers.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace c2g
