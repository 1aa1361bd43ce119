#pragma once
// The parameters of a robot source: how a request places the robot it names. The robot itself (a name on the server,
// or a robot file's text with the URDF and meshes it names) is the payload, as a workspace's bytes are; these rows
// are what a request sets beside it, in the order of idl/c2g.idl's WorkspaceSource after the workspace fields (which
// the content hash follows, docs/service.md). An optional vector row travels as `has_<name>` and `<name>` on the wire.
// A new row changes every workspace id and routing key, as a workspace-source row does: bump the content-hash tags
// with it (c2g/params/field.hpp).
#include <optional>

#include "c2g/params/field.hpp"

namespace c2g {

// "x,y[,z]" in metres (z = 0 when left out); unset: the robot file's own value.
using OptionalVec3 = std::optional<Vec3>;

// clang-format off
#define C2G_ROBOT_SOURCE_FIELDS(X)                                                                                   \
  X(::c2g::OptionalVec3, base, std::nullopt, "", "m", "robot base",                                                  \
    "where the robot's base stands, x,y[,z] in the workspace frame; unset = the robot file's base", false)
// clang-format on

struct RobotSourceParams {
  C2G_ROBOT_SOURCE_FIELDS(C2G_PARAM_MEMBER)
};

C2G_FIELD_VISITORS(RobotSourceParams, C2G_ROBOT_SOURCE_FIELDS)

}  // namespace c2g
