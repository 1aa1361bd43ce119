#pragma once
// The parameters of a workspace source (overhead image, overhead depth image, OctoMap): one row each, in the order
// of idl/c2g.idl's WorkspaceSource (which the content hash of a workspace id follows, docs/service.md). The engine
// reads them (c2g/workspace/workspace_source.hpp), the protocol carries them, the CLI and Python set them.
#include "c2g/params/field.hpp"

// clang-format off
#define C2G_WORKSPACE_SOURCE_FIELDS(X)                                                                                \
  X(double, mpp, 1.0 / 256.0, "image", "m/px", "metres per pixel", "size of one pixel", true)      \
  X(int, threshold, 128, "image", "grey level", "grey threshold", "grey below this is an obstacle, in [1, 255]", true) \
  X(double, extrude, 0.0, "image", "m", "extrusion height",                                                           \
    "robot on a table (arm3): obstacle height above the table; 0 = refuse such a robot", false)                       \
  X(double, fx, 0.0, "depth", "px", "focal lengths", "focal length along the image's columns", false)                 \
  X(double, fy, 0.0, "depth", "px", "focal lengths", "focal length along the image's rows", false)                    \
  X(double, cx, 0.0, "depth", "px", "principal point", "principal point, column", false)                              \
  X(double, cy, 0.0, "depth", "px", "principal point", "principal point, row", false)                                 \
  X(::c2g::Vec3, cam_pos, (::c2g::Vec3{0, 0, 1}), "depth", "m", "camera position",                                    \
    "camera position x,y,z in the workspace frame", false)                                                            \
  X(::c2g::Vec3, cam_rpy, (::c2g::Vec3{3.141592653589793, 0, 0}), "depth", "rad", "camera position",                  \
    "camera roll,pitch,yaw (pi,0,0 looks straight down)", false)                                                      \
  X(double, depth_resolution, 0.02, "depth", "m", "depth map resolution", "voxel edge of the built map", true)        \
  X(double, max_range, 5.0, "depth", "m", "maximum range", "readings farther than this are skipped", true)
// clang-format on

namespace c2g {

// Every field with its default; a kind ignores the fields it does not use.
struct SourceParams {
  C2G_WORKSPACE_SOURCE_FIELDS(C2G_PARAM_MEMBER)
};

C2G_FIELD_VISITORS(SourceParams, C2G_WORKSPACE_SOURCE_FIELDS)

}  // namespace c2g
