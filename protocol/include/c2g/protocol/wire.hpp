#pragma once
// Conversions between the protocol's plain types (types.hpp) and the IDL types that fastddsgen generates from
// idl/c2g.idl, both ways: the client converts what it sends and receives here, and so does the server.
#include <vector>

#include "c2g/msg/c2g.h"
#include "c2g/protocol/types.hpp"

namespace c2g::wire {

msg::Status to_wire(Status s);
// A value outside the enum (a newer peer) reads as internal_error.
Status from_wire(msg::Status s);

// robot, robot_yaml and source of a KIND_LOAD_WORKSPACE request; upload_of moves the bytes out of `req`.
void put_upload(const WorkspaceUpload& up, msg::Request* req);
WorkspaceUpload upload_of(msg::Request&& req);

// Timing options of a plan request; a zero scaling or sample period on the wire reads as its default.
msg::TimingRequest to_wire(const TimingParams& t);
TimingParams from_wire(const msg::TimingRequest& w);

msg::PlanResult to_wire(const GoalResult& g);
GoalResult from_wire(const msg::PlanResult& r);

msg::ServerStatus to_wire(const ServerStatus& s);
ServerStatus from_wire(const msg::ServerStatus& s);

msg::Vector to_wire(const std::vector<double>& v);

}  // namespace c2g::wire
