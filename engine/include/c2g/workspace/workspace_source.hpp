#pragma once
// Workspace sources: overhead image, overhead depth image, OctoMap. Each throws InputError with a clear message.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "c2g/params/robot_params.hpp"
#include "c2g/params/workspace_params.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/workspace/workspace.hpp"

namespace c2g {

// The parameters of each source (mpp, threshold, extrude for images; fx ... max_range for depth images: a pinhole
// camera, docs/depth_camera.md: pixel (row v, column u) with reading d metres is the point
// ((u + 0.5 - cx) d / fx, (v + 0.5 - cy) d / fy, d) in the camera frame (x right, y down, z along the optical axis),
// placed by cam_pos and R = Rz(yaw) Ry(pitch) Rx(roll); the default roll pi looks straight down with row 0 toward
// +y, as the overhead image's frame) are the rows of c2g/params/workspace_params.hpp, with their defaults.

// Largest image side we accept (pixels), and largest file (bytes).
constexpr int kMaxImageSide = 8192;
constexpr std::size_t kMaxInputBytes = 256u * 1024u * 1024u;

// Overhead image bytes (any format OpenCV decodes). Planar: one layer around z = 0. Arm3: boxes on the table.
Workspace workspace_from_image(const std::vector<uint8_t>& bytes, const RobotModel& robot, const SourceParams& opt,
                               const std::string& name = "image");
Workspace workspace_from_gray(const std::vector<uint8_t>& gray, int rows, int cols, const RobotModel& robot,
                              const SourceParams& opt, const std::string& name = "image");
// OctoMap .bt (binary) or .ot (full) bytes, cropped to the robot's reach.
Workspace workspace_from_octomap(const std::vector<uint8_t>& bytes, const RobotModel& robot,
                                 const std::string& name = "octomap");
// 16-bit millimetre depth image -> points -> voxels on the robot's reach grid. For a robot on a table, readings
// within one voxel above the table plane (or below it) are the table, and each reading above fills its voxel
// column down to the table; zero readings and readings beyond max_range add nothing.
Workspace workspace_from_depth(const std::vector<uint8_t>& bytes, const RobotModel& robot, const SourceParams& opt,
                               const std::string& name = "depth");

// Reads a whole file; throws InputError if missing, empty or larger than kMaxInputBytes.
std::vector<uint8_t> read_file_bytes(const std::string& path);

// Dispatch on the file kind ("image", "depth", "octomap"); kind "" guesses from the extension.
struct WorkspaceSpec {
  std::string kind;  // image | depth | octomap | "" (guess from name)
  std::string name;  // file name (for guessing and messages)
  SourceParams params;
  RobotSourceParams robot;  // where the robot stands (c2g/params/robot_params.hpp)
};
std::string guess_workspace_kind(const std::string& name);

// The robot standing where `spec` puts it: a copy at spec.robot.base when set, else `robot` itself (never changed).
std::shared_ptr<const RobotModel> place_robot(std::shared_ptr<const RobotModel> robot, const WorkspaceSpec& spec);

// A workspace and the robot placed in it: the base travels with the workspace into the scene.
struct PlacedWorkspace {
  std::shared_ptr<const RobotModel> robot;
  Workspace workspace;
};
PlacedWorkspace load_workspace(const std::vector<uint8_t>& bytes, std::shared_ptr<const RobotModel> robot,
                               const WorkspaceSpec& spec);

}  // namespace c2g
