#pragma once
// Engine status <-> wire status. Spelled out (not a cast) so that reordering either enum cannot silently change
// what clients read; a test checks that the names agree.
#include "c2g/client/client.hpp"
#include "c2g/common/status.hpp"

namespace c2g::server {

inline msg::Status to_wire(Status s) {
  switch (s) {
    case Status::kOk:
      return msg::Status::STATUS_OK;
    case Status::kStartInCollision:
      return msg::Status::STATUS_START_IN_COLLISION;
    case Status::kGoalInCollision:
      return msg::Status::STATUS_GOAL_IN_COLLISION;
    case Status::kOutOfLimits:
      return msg::Status::STATUS_OUT_OF_LIMITS;
    case Status::kUnreachable:
      return msg::Status::STATUS_UNREACHABLE;
    case Status::kNoSolution:
      return msg::Status::STATUS_NO_SOLUTION;
    case Status::kBadRequest:
      return msg::Status::STATUS_BAD_REQUEST;
    case Status::kUnknownWorkspace:
      return msg::Status::STATUS_UNKNOWN_WORKSPACE;
    case Status::kTimeout:
      return msg::Status::STATUS_TIMEOUT;
    case Status::kInternalError:
      return msg::Status::STATUS_INTERNAL_ERROR;
  }
  return msg::Status::STATUS_INTERNAL_ERROR;
}

}  // namespace c2g::server
