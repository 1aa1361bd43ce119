#pragma once
// The empty voxel grid over a robot's reach at a given resolution, aligned to multiples of the resolution (as
// OctoMap's voxels are), shared by the OctoMap and depth-image sources. Throws InputError above the size limit.
#include <string>

#include "c2g/robot/robot_model.hpp"
#include "c2g/workspace/workspace.hpp"

namespace c2g {

Workspace reach_grid(const RobotModel& robot, double resolution, const std::string& name);

}  // namespace c2g
