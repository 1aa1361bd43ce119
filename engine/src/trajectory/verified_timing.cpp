#include "c2g/trajectory/verified_timing.hpp"

#include <cmath>

#include "c2g/common/status.hpp"

namespace c2g {

JointRates timing_rates(const RobotModel& robot, const TimingOptions& opt) {
  auto in_unit = [](double v, const char* what) {
    if (!(v > 0 && v <= 1)) throw InputError(std::string(what) + " must be in (0, 1], got " + std::to_string(v));
  };
  in_unit(opt.velocity_scaling, "velocity scaling");
  in_unit(opt.acceleration_scaling, "acceleration scaling");
  if (!(opt.sample_period > 0 && opt.sample_period <= 10))
    throw InputError("sample period must be in (0, 10] s, got " + std::to_string(opt.sample_period));
  if (!(opt.path_tolerance >= 0 && opt.path_tolerance <= 1))
    throw InputError("path tolerance must be in [0, 1] rad, got " + std::to_string(opt.path_tolerance));
  JointRates r;
  for (int j = 0; j < robot.dof(); ++j) {
    const JointLimit& l = robot.limits()[static_cast<std::size_t>(j)];
    if (!(l.max_velocity > 0) || !(l.max_acceleration > 0))
      throw InputError("timing needs max_velocity and max_acceleration of every planned joint; " + robot.joint_name(j) +
                       " has " + (l.max_velocity > 0 ? "no max_acceleration" : "no max_velocity") +
                       " in the robot file");
    r.velocity.push_back(l.max_velocity * opt.velocity_scaling);
    r.acceleration.push_back(l.max_acceleration * opt.acceleration_scaling);
  }
  return r;
}

VerifiedTiming time_verified_path(const Path& path, const CollisionChecker& checker, const TimingOptions& opt) {
  const JointRates rates = timing_rates(checker.robot(), opt);
  VerifiedTiming out;
  std::vector<double> tolerance(path.size(), opt.path_tolerance);
  // The straight pieces lie on the verified segments; each arc is checked as a curve. A blend that fails is halved
  // (its arc stays closer to the free corner) up to 8 times, then the corner is stopped at.
  for (int round = 0; round <= 9; ++round) {
    const BlendedPath blended(path, tolerance);
    bool all_free = true;
    for (std::size_t i = 1; i + 1 < path.size(); ++i) {
      const int a = blended.corner_arcs()[i];
      if (a < 0) continue;
      const auto& arc = blended.pieces()[static_cast<std::size_t>(a)];
      if (checker.curve_free([&](double s) { return blended.q(arc.s0 + s); }, arc.length)) continue;
      all_free = false;
      if (round == 0) ++out.blends_tightened;
      tolerance[i] = round < 8 ? tolerance[i] / 2 : 0.0;
      if (round == 8) ++out.corners_stopped;
    }
    if (all_free) {
      out.timed = time_optimal(blended, rates, opt.sample_period);
      return out;
    }
  }
  throw std::logic_error("time_verified_path: a corner without blend must pass");  // unreachable: tolerance 0
}

}  // namespace c2g
