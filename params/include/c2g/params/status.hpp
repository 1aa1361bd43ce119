#pragma once
// The outcome of a planning call, written once for the engine, the protocol, the client and every surface. The
// names are the contract (docs/contract.md: CLI JSON, Python, ServerStatus); the order is idl/c2g.idl's `Status`,
// value for value, and the third column is that enumerator (protocol/src/wire.cpp checks each one). A new status
// is one row here and one enumerator appended to the IDL.
#include <cstddef>
#include <iterator>
#include <string>

namespace c2g {

// X(enumerator, name, IDL enumerator)
#define C2G_STATUSES(X)                                                                    \
  X(kOk, "ok", STATUS_OK)                                                                  \
  X(kStartInCollision, "start_in_collision", STATUS_START_IN_COLLISION)                    \
  X(kGoalInCollision, "goal_in_collision", STATUS_GOAL_IN_COLLISION)                       \
  X(kOutOfLimits, "out_of_limits", STATUS_OUT_OF_LIMITS)                                   \
  X(kUnreachable, "unreachable", STATUS_UNREACHABLE)                                       \
  X(kNoSolution, "no_solution", STATUS_NO_SOLUTION)                                        \
  X(kBadRequest, "bad_request", STATUS_BAD_REQUEST)                                        \
  X(kUnknownWorkspace, "unknown_workspace", STATUS_UNKNOWN_WORKSPACE)                      \
  X(kTimeout, "timeout", STATUS_TIMEOUT)                                                   \
  X(kInternalError, "internal_error", STATUS_INTERNAL_ERROR)                               \
  /* service only: the server's queue was full and the request was not run; retry later */ \
  X(kBusy, "busy", STATUS_BUSY)

#define C2G_STATUS_ENUMERATOR(e, name, idl) e,
enum class Status { C2G_STATUSES(C2G_STATUS_ENUMERATOR) };
#undef C2G_STATUS_ENUMERATOR

namespace detail {
#define C2G_STATUS_NAME(e, name, idl) name,
inline constexpr const char* kStatusNames[] = {C2G_STATUSES(C2G_STATUS_NAME)};
#undef C2G_STATUS_NAME
}  // namespace detail

inline constexpr std::size_t kStatusCount = std::size(detail::kStatusNames);

// "ok", "start_in_collision", ...; "internal_error" for a value outside the enum (a newer peer's).
inline const char* to_string(Status s) {
  const auto i = static_cast<std::size_t>(s);
  return i < kStatusCount ? detail::kStatusNames[i] : "internal_error";
}

// Inverse of to_string; false for an unknown name.
inline bool status_from_string(const std::string& name, Status* out) {
  for (std::size_t i = 0; i < kStatusCount; ++i) {
    if (name == detail::kStatusNames[i]) {
      *out = static_cast<Status>(i);
      return true;
    }
  }
  return false;
}

}  // namespace c2g
