#pragma once
// A picture of a robot's capsules in a few configurations: top view (x-y) and side view (x-z), metres on both axes.
#include <string>
#include <vector>

#include "c2g/common/types.hpp"
#include "c2g/robot/robot_model.hpp"

namespace c2g {

void write_robot_png(const std::string& path, const RobotModel& robot, const std::vector<Config>& poses,
                     const std::string& title);

}  // namespace c2g
