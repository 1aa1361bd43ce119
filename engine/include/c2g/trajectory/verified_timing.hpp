#pragma once
// The timing of a verified plan: its corners blended within the path tolerance, every blend proven collision-free by
// the same checker as the plan (a blend it cannot prove is tightened, and at last the corner is stopped at), then
// timed time-optimally under the robot's joint limits.
#include "c2g/cmap/collision_checker.hpp"
#include "c2g/trajectory/time_parameterization.hpp"

namespace c2g {

struct VerifiedTiming {
  TimedTrajectory timed;
  int blends_tightened = 0;  // corners whose blend was narrowed to pass the check
  int corners_stopped = 0;   // corners stopped at (no blend passed)
};

// `path` must be verified (every segment free). Throws InputError naming the option out of range or the joint
// without max_velocity / max_acceleration.
VerifiedTiming time_verified_path(const Path& path, const CollisionChecker& checker, const TimingOptions& opt);

// The joints' scaled limits for `opt` (the same refusals).
JointRates timing_rates(const RobotModel& robot, const TimingOptions& opt);

}  // namespace c2g
