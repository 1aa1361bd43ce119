// The learned planner: follow the negative gradient of the generated cost-to-go from the start to the goal.
// c2g-raw returns the path as it is (verification decides); c2g verifies each segment and repairs the first
// failure, or a stall, with lazy A* on the C-map from the last valid waypoint.
#include <cmath>

#include "c2g/common/timer.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/planning/planners.hpp"
#include "c2g/planning/planning_scene.hpp"

namespace c2g {

namespace {

struct Descent {
  Path path;
  bool reached = false;
  std::string why;  // when not reached
};

// Normalised gradient steps of fixed length h. The ideal cost-to-go has unit slope along shortest paths
// (|grad| = 1), so a normalised step advances h along the path whatever the network's scale error; h is half a
// C-map cell, below the resolution the network learned from. Within 1.5 h of the goal we join it exactly.
Descent follow_gradient(const C2GFunction& f, const RobotModel& robot, const CMap& m, const Config& start,
                        const Config& goal) {
  Descent out;
  double cell = std::numeric_limits<double>::infinity(), span = 0;
  for (int j = 0; j < m.dims(); ++j) {
    cell = std::min(cell, m.step(j));
    span += robot.limits()[j].max - robot.limits()[j].min;
  }
  const double h = 0.5 * cell;
  const int budget = static_cast<int>(4 * span / h);  // four times the longest axis-aligned tour
  Config q = start;
  out.path.push_back(q);
  double best = std::numeric_limits<double>::infinity();
  int since_best = 0;
  Eigen::VectorXd grad;
  for (int k = 0; k < budget; ++k) {
    if ((q - goal).norm() <= 1.5 * h) {
      out.path.push_back(goal);
      out.reached = true;
      return out;
    }
    const double v = f.value_and_gradient(q, &grad);
    const double gn = grad.norm();
    if (!(gn > 1e-9) || !std::isfinite(v)) {
      out.why = "zero gradient (a flat spot of the learned cost-to-go)";
      return out;
    }
    if (v < best - 1e-6) {
      best = v;
      since_best = 0;
    } else if (++since_best > 12) {
      out.why = "local minimum: no progress for 12 steps";
      return out;
    }
    Config next = q - h * grad / gn;
    for (int j = 0; j < robot.dof(); ++j) next[j] = std::clamp(next[j], robot.limits()[j].min, robot.limits()[j].max);
    // Oscillation: coming back to where we were two steps ago.
    if (out.path.size() >= 2 && (next - out.path[out.path.size() - 2]).norm() < 0.25 * h) {
      out.why = "oscillation between two waypoints";
      return out;
    }
    q = next;
    out.path.push_back(q);
  }
  out.why = "step budget exhausted";
  return out;
}

class C2GPlanner : public Planner {
 public:
  explicit C2GPlanner(bool repair) : repair_(repair) {}
  std::string name() const override { return repair_ ? "c2g" : "c2g-raw"; }

  PlannerOutput plan(PlanningScene& scene, const Config& start, const Config& goal, const PlanOptions& opt) override {
    PlannerOutput out;
    if (!scene.model()) {
      out.status = Status::kBadRequest;
      out.message = name() + " needs a trained model (--model DIR) for the " + scene.robot().kind() + " robot";
      return out;
    }
    Timer t;
    auto fn = scene.c2g_function(goal);
    out.time_ms["network"] = t.ms();
    t.reset();
    Descent d = follow_gradient(*fn, scene.robot(), scene.cmap(), start, goal);
    out.time_ms["descent"] = t.ms();
    if (!repair_) {
      out.path = std::move(d.path);
      out.status = d.reached ? Status::kOk : Status::kNoSolution;
      if (!d.reached) out.message = "gradient following stopped: " + d.why;
      return out;
    }
    t.reset();
    const int bad = d.reached ? scene.checker().first_invalid_segment(d.path) : -1;
    out.time_ms["verify"] = t.ms();
    if (d.reached && bad < 0) {
      out.path = std::move(d.path);
      out.status = Status::kOk;
      out.verified = true;
      return out;
    }
    // Keep the verified prefix and let A* finish from its last waypoint (back off if that one cannot snap).
    t.reset();
    int keep = bad >= 0 ? bad : static_cast<int>(d.path.size()) - 1;
    if (!d.reached) {
      const int prefix_bad = scene.checker().first_invalid_segment(d.path);
      if (prefix_bad >= 0) keep = std::min(keep, prefix_bad);
    }
    for (; keep >= 0; keep = keep > 8 ? keep - 8 : keep - 1) {
      PlannerOutput rest = lazy_grid_astar(scene, d.path[static_cast<std::size_t>(keep)], goal, opt.smooth);
      if (rest.status != Status::kOk) continue;
      out.path.assign(d.path.begin(), d.path.begin() + keep);
      out.path.insert(out.path.end(), rest.path.begin(), rest.path.end());
      out.status = Status::kOk;
      out.repaired = true;
      out.verified = true;
      out.time_ms["repair"] = t.ms();
      return out;
    }
    out.status = Status::kNoSolution;
    out.message = "gradient following failed and A* repair found no path";
    return out;
  }

 private:
  bool repair_;
};

}  // namespace

std::unique_ptr<Planner> make_c2g_planner(bool repair) { return std::make_unique<C2GPlanner>(repair); }

}  // namespace c2g
