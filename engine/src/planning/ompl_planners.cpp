// RRT and RRT-Connect from OMPL, with our FCL checker as the state validity checker and OMPL's path simplifier.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "c2g/common/timer.hpp"
#include "c2g/planning/planners.hpp"
#include "c2g/planning/planning_scene.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace c2g {

namespace {

class OmplPlanner : public Planner {
 public:
  explicit OmplPlanner(SamplingPlanner kind) : kind_(kind) {}
  std::string name() const override { return kind_ == SamplingPlanner::kRRT ? "rrt" : "rrtconnect"; }

  PlannerOutput plan(PlanningScene& scene, const Config& start, const Config& goal, const PlanOptions& opt) override {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const RobotModel& robot = scene.robot();
    const int dof = robot.dof();
    auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
    ob::RealVectorBounds bounds(dof);
    for (int j = 0; j < dof; ++j) {
      bounds.setLow(j, robot.limits()[j].min);
      bounds.setHigh(j, robot.limits()[j].max);
    }
    space->setBounds(bounds);
    og::SimpleSetup ss(space);
    const CollisionChecker& checker = scene.checker();
    ss.setStateValidityChecker([&checker, dof](const ob::State* s) {
      const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
      Config q(dof);
      for (int j = 0; j < dof; ++j) q[j] = v->values[j];
      return !checker.in_collision(q);
    });
    // OMPL steps motions by a fraction of the space extent in the Euclidean norm; this keeps its steps at or
    // below our verification resolution (which is in the max norm).
    ss.getSpaceInformation()->setStateValidityCheckingResolution(kVerifyResolution / space->getMaximumExtent());
    ob::ScopedState<> s(space), g(space);
    for (int j = 0; j < dof; ++j) {
      s[j] = start[j];
      g[j] = goal[j];
    }
    ss.setStartAndGoalStates(s, g);
    if (kind_ == SamplingPlanner::kRRT)
      ss.setPlanner(std::make_shared<og::RRT>(ss.getSpaceInformation()));
    else
      ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
    PlannerOutput out;
    Timer t;
    const ob::PlannerStatus st = ss.solve(ob::timedPlannerTerminationCondition(opt.timeout_s));
    out.time_ms["search"] = t.ms();
    if (st != ob::PlannerStatus::EXACT_SOLUTION) {
      out.status = st == ob::PlannerStatus::TIMEOUT || st == ob::PlannerStatus::APPROXIMATE_SOLUTION
                       ? Status::kTimeout
                       : Status::kNoSolution;
      out.message = name() + " found no path within " + std::to_string(opt.timeout_s) + " s (" + st.asString() + ")";
      return out;
    }
    t.reset();
    ss.simplifySolution();
    out.time_ms["simplify"] = t.ms();
    const og::PathGeometric& path = ss.getSolutionPath();
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
      const auto* v = path.getState(i)->as<ob::RealVectorStateSpace::StateType>();
      Config q(dof);
      for (int j = 0; j < dof; ++j) q[j] = v->values[j];
      out.path.push_back(q);
    }
    // OMPL ends within its goal tolerance; pin both ends to the exact query (the verifier checks the result).
    if (out.path.empty() || out.path.front() != start) out.path.insert(out.path.begin(), start);
    if (out.path.back() != goal) out.path.push_back(goal);
    out.status = Status::kOk;
    return out;
  }

 private:
  SamplingPlanner kind_;
};

}  // namespace

std::unique_ptr<Planner> make_ompl_planner(SamplingPlanner kind) { return std::make_unique<OmplPlanner>(kind); }

}  // namespace c2g
