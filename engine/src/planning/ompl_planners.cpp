// RRT and RRT-Connect from OMPL, with the product's collision checker for states and motions, and OMPL's simplifier.
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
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

// OMPL seeds each random number generator from one process-wide sequence, so a plan depends on every plan before
// it. A request's non-zero seed instead seeds each generator this plan uses (the planner's, its state sampler's and
// the simplifier's): the same request gives the same path in any process. Seed 0 keeps OMPL's own seeding (random).
// `stream` keeps the generators of one plan apart.
template <typename Base>
class Seeded : public Base {
 public:
  template <typename... Args>
  Seeded(unsigned seed, unsigned stream, Args&&... args) : Base(std::forward<Args>(args)...) {
    if (seed != 0) this->rng_.setLocalSeed(seed ^ (stream * 0x9E3779B9u));
  }
};

}  // namespace

PlanResult sampling_plan(const PlanningScene& scene, SamplingPlanner kind, const PlanQuery& query,
                         const SamplingSettings& settings) {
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
  const unsigned seed = query.options.seed;
  if (seed != 0)
    space->setStateSamplerAllocator([seed](const ob::StateSpace* sp) -> ob::StateSamplerPtr {
      return std::make_shared<Seeded<ob::RealVectorStateSampler>>(seed, 1, sp);
    });
  og::SimpleSetup ss(space);
  const CollisionChecker& checker = scene.checker();
  auto config = [dof](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    Config q(dof);
    for (int j = 0; j < dof; ++j) q[j] = v->values[j];
    return q;
  };
  ss.setStateValidityChecker([&checker, config](const ob::State* s) { return !checker.in_collision(config(s)); });
  // Motions are checked by the product's checker, as every planner's are (certified where the clearance allows, else
  // at the verification resolution), so an OMPL path passes verification by construction.
  class Motions : public ob::MotionValidator {
   public:
    Motions(const ob::SpaceInformationPtr& si, const CollisionChecker& c, std::function<Config(const ob::State*)> f)
        : ob::MotionValidator(si), checker_(c), config_(std::move(f)) {}
    bool checkMotion(const ob::State* a, const ob::State* b) const override {
      const bool ok = si_->isValid(b) && checker_.segment_free(config_(a), config_(b));
      ok ? ++valid_ : ++invalid_;
      return ok;
    }
    bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last) const override {
      // Only called by planners that use partial motions (not RRT or RRT-Connect); a bisection would do, but the
      // conservative answer keeps the contract.
      const bool ok = checkMotion(a, b);
      if (!ok) {
        si_->copyState(last.first, a);
        last.second = 0;
      }
      return ok;
    }

   private:
    const CollisionChecker& checker_;
    std::function<Config(const ob::State*)> config_;
  };
  ss.getSpaceInformation()->setMotionValidator(std::make_shared<Motions>(ss.getSpaceInformation(), checker, config));
  ob::ScopedState<> s(space), g(space);
  for (int j = 0; j < dof; ++j) {
    s[j] = query.start[j];
    g[j] = query.goal[j];
  }
  ss.setStartAndGoalStates(s, g);
  if (kind == SamplingPlanner::kRRT)
    ss.setPlanner(std::make_shared<Seeded<og::RRT>>(seed, 0, ss.getSpaceInformation()));
  else
    ss.setPlanner(std::make_shared<Seeded<og::RRTConnect>>(seed, 0, ss.getSpaceInformation()));
  PlanResult out;
  Timer t;
  const Termination& stop = query.stop;
  const ob::PlannerStatus st = ss.solve(ob::PlannerTerminationCondition([&stop] { return stop(); }));
  out.time_ms["search"] = t.ms();
  if (st != ob::PlannerStatus::EXACT_SOLUTION) {
    out.status = st == ob::PlannerStatus::TIMEOUT || st == ob::PlannerStatus::APPROXIMATE_SOLUTION
                     ? Status::kTimeout
                     : Status::kNoSolution;
    // The call's deadline is the earlier of timeout_s and the request's whole budget (stop_by).
    out.message = std::string("no path found (") + st.asString() + ")" +
                  (stop() ? std::string(": ") + stop.reason() + " (" + std::to_string(query.options.timeout_s) +
                                " s or the request's budget, whichever came first)"
                          : std::string());
    return out;
  }
  if (settings.simplify) {
    t.reset();
    // The simplifier's own time is bounded by the same condition.
    Seeded<og::PathSimplifier> simplifier(seed, 2, ss.getSpaceInformation(), ss.getGoal());
    simplifier.simplify(ss.getSolutionPath(), ob::PlannerTerminationCondition([&stop] { return stop(); }));
    out.time_ms["simplify"] = t.ms();
  }
  const og::PathGeometric& path = ss.getSolutionPath();
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.trajectory.push_back(config(path.getState(i)));
  // OMPL ends within its goal tolerance; pin both ends to the exact query (the verifier checks the result).
  if (out.trajectory.empty() || out.trajectory.front() != query.start)
    out.trajectory.insert(out.trajectory.begin(), query.start);
  if (out.trajectory.back() != query.goal) out.trajectory.push_back(query.goal);
  out.status = Status::kOk;
  return out;
}

namespace {

class OmplPlanner : public Planner {
 public:
  OmplPlanner(const std::string& name, SamplingPlanner kind, SamplingSettings settings)
      : Planner(name), kind_(kind), settings_(settings) {}
  PlanResult plan(const PlanningScene& scene, const PlanQuery& query) override {
    return sampling_plan(scene, kind_, query, settings_);
  }

 private:
  SamplingPlanner kind_;
  SamplingSettings settings_;
};

}  // namespace

std::unique_ptr<Planner> make_ompl_planner(const std::string& name, SamplingPlanner kind, SamplingSettings settings) {
  return std::make_unique<OmplPlanner>(name, kind, settings);
}

}  // namespace c2g
