#pragma once
// Wire requests <-> the planning service, as plain functions (no DDS entity, no state): what a request asks of
// PlanningService, and how its outcome fills the reply.
#include <string>

#include "c2g/msg/c2g.h"
#include "c2g/server/planning_service.hpp"

namespace c2g::server {

// "load", "plan", "cmap", "drop" (log lines).
const char* kind_name(msg::RequestKind k);
// The plan query of a KIND_PLAN request.
GoalsQuery query_of(const msg::Request& req);
// A reply to `req` from server `server_id` with the correlation fields copied and nothing else set.
msg::Reply reply_to(const msg::Request& req, const std::string& server_id);
// The plan outcome's status, message and results in `rep`.
void fill_plan(const PlanOutcome& o, msg::Reply* rep);
// What the service says of itself in the server's status: its cache, robots, planners and time budgets.
void fill_status(const PlanningService& service, ServerStatus* st);
// Runs a load, C-map or drop request (a plan too, all goals at once) on `service`; the outcome goes into `rep`.
// The request's upload bytes are moved out.
void handle(PlanningService& service, msg::Request& req, msg::Reply* rep);

}  // namespace c2g::server
