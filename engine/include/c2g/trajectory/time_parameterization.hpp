#pragma once
// Time-optimal timing of a path under joint velocity and acceleration limits (issue 21): the corners are blended
// (blended_path.hpp), then the speed along the path is the largest that the limits allow at every point, found by the
// reachability method on a grid of the arc length (Pham and Pham, "A New Approach to Time-Optimal Path
// Parameterization based on Reachability Analysis", 2018): a backward pass computes, at each grid point, the largest
// speed from which the end can still be reached, and a forward pass accelerates as hard as the limits and that speed
// allow. Each interval's step is a two-variable linear program (speed^2 at its start, the path acceleration), solved
// exactly. Only the blends' arcs need a grid: the path acceleration is constant between grid points, the limits are
// imposed at both ends of each interval, and intervals turn by at most 0.005 rad, so that the limits hold in between
// (within 0.02%, which the limits are shrunk by). A straight piece is one interval solved in closed form (its limits
// do not depend on the speed: accelerate, cruise, brake). Jerk is not limited.
#include <string>
#include <vector>

#include "c2g/common/types.hpp"
#include "c2g/params/plan_result.hpp"
#include "c2g/params/timing_params.hpp"
#include "c2g/trajectory/blended_path.hpp"

namespace c2g {

// TimingOptions (velocity and acceleration scaling, sample period, path tolerance): c2g/params/timing_params.hpp.

// One row per sample, one column per joint (row-major, as the JSON and numpy forms are).
using SampleRows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

using TimedTrajectory = BasicTimed<SampleRows>;  // c2g/params/plan_result.hpp

// Joint limits of the timing, per joint (rad/s, rad/s^2), already scaled.
struct JointRates {
  std::vector<double> velocity, acceleration;
};

// The fastest timing of `path` within `rates`, sampled every `sample_period` seconds; starts and ends at rest.
TimedTrajectory time_optimal(const BlendedPath& path, const JointRates& rates, double sample_period);

// The stopping time of a straight piece of joint-space length `length` along unit direction `u` from rest to rest
// (trapezoidal or triangular speed profile): the reference of the tests and the bound "stop at every waypoint".
double rest_to_rest_time(double length, const Config& u, const JointRates& rates);

}  // namespace c2g
