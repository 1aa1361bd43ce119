#pragma once
// A figure of a timed trajectory: q(t), qd(t) and qdd(t) per joint in three stacked panels, with the velocity and
// acceleration limits drawn (seconds, radians, rad/s, rad/s^2).
#include <string>
#include <vector>

#include "c2g/trajectory/time_parameterization.hpp"

namespace c2g {

void write_timing_png(const std::string& path, const TimedTrajectory& timed, const JointRates& rates,
                      const std::vector<std::string>& joint_names, const std::string& title);

}  // namespace c2g
