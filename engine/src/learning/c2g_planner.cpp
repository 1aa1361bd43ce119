// The learned planner: follow the negative gradient of the generated cost-to-go from the start to the goal, checking
// each step. c2g-raw answers no_solution where the descent stalls; c2g first descends lazily (steps tested on the
// C-map, the path certified at the goal), then goes on with the certified descent where that fails, and repairs a
// stall with lazy A* on the C-map from the last waypoint.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "c2g/common/timer.hpp"
#include "c2g/learning/learned_context.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/planning/planners.hpp"
#include "c2g/planning/planning_scene.hpp"

namespace c2g {

namespace {

struct Descent {
  Path path;
  bool reached = false;
  bool stopped = false;  // by the termination condition
  std::string why;       // when not reached
};

// Unit directions turned away from d (unit) by `degrees`, toward each direction of an orthonormal basis of d's
// complement and their diagonals, so that every side of d is tried.
std::vector<Eigen::VectorXd> turned_directions(const Eigen::VectorXd& d, double degrees) {
  const int n = static_cast<int>(d.size());
  std::vector<Eigen::VectorXd> basis;
  for (int j = 0; j < n && static_cast<int>(basis.size()) < n - 1; ++j) {
    Eigen::VectorXd u = Eigen::VectorXd::Unit(n, j) - d[j] * d;
    for (const auto& b : basis) u -= u.dot(b) * b;
    if (u.norm() > 1e-6) basis.push_back(u.normalized());
  }
  std::vector<Eigen::VectorXd> sides;
  for (std::size_t i = 0; i < basis.size(); ++i) {
    sides.push_back(basis[i]);
    sides.push_back(-basis[i]);
    for (std::size_t k = i + 1; k < basis.size(); ++k)
      for (double s : {1.0, -1.0}) {
        sides.push_back((basis[i] + s * basis[k]).normalized());
        sides.push_back(-(basis[i] + s * basis[k]).normalized());
      }
  }
  std::vector<Eigen::VectorXd> out;
  const double a = degrees * M_PI / 180;
  for (const auto& u : sides) out.push_back(std::cos(a) * d + std::sin(a) * u);
  return out;
}

// Unit directions to every neighbour of a grid cell in n dimensions (8 in 2-D, 26 in 3-D).
std::vector<Eigen::VectorXd> neighbour_directions(int n) {
  std::vector<Eigen::VectorXd> out;
  for (int code = 0, total = static_cast<int>(std::pow(3, n)); code < total; ++code) {
    Eigen::VectorXd d(n);
    for (int j = 0, c = code; j < n; ++j, c /= 3) d[j] = c % 3 - 1;
    if (d.norm() > 0) out.push_back(d.normalized());
  }
  return out;
}

// In 2-D a C-obstacle's boundary is a closed curve (the joint limits count as boundary), and walking along it with the
// obstacle kept on one side leaves any local minimum that the learned function has beside it: where the smoothed
// network rounds a thin obstacle's tip off, the shortest path goes around the tip while the learned value first rises.
// From q, whose gradient step `down` collides, the walk takes steps of length `len`, each turned toward the obstacle
// as far as a free one allows (probing from 60 degrees toward it to 150 degrees away), and stops as soon as the
// learned value is below `below`: the descent resumes there. Every step is checked as the descent's are. Returns the
// walk, or an empty path where it found no such point within `steps` steps or the termination condition stopped it.
template <class StepFree>
Path walk_boundary(const C2GFunction& f, const RobotModel& robot, const Config& q, const Eigen::VectorXd& down,
                   int side, double len, int steps, double below, const StepFree& step_free, const Termination& stop) {
  auto turn = [](const Eigen::VectorXd& d, double degrees) {
    const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
    Eigen::VectorXd r(2);
    r << c * d[0] - s * d[1], s * d[0] + c * d[1];
    return r;
  };
  Path walk;
  Eigen::VectorXd dir = turn(down, -side * 90.0);  // along the boundary, the obstacle on the `side` hand
  Config p = q;
  for (int s = 0; s < steps && !stop(); ++s) {
    bool moved = false;
    for (double a : {60.0, 30.0, 0.0, -30.0, -60.0, -90.0, -120.0, -150.0}) {
      const Eigen::VectorXd d = turn(dir, side * a);
      const Config c = p + len * d;
      if (robot.within_limits(c) && step_free(p, c)) {
        p = c;
        dir = d;
        moved = true;
        break;
      }
    }
    if (!moved) break;
    walk.push_back(p);
    if (f.value(p) < below) return walk;
  }
  return {};
}

// Step rule. Normalised steps of length h: the ideal cost-to-go has unit slope along shortest paths (|grad| = 1), so
// a normalised step advances h along the path whatever the network's scale error; h is half a C-map cell, below the
// resolution the network learned from. Where the learned value still falls at the end of a longer step the step
// doubles, up to max_step_cells: open space costs few steps, and the certified checker makes a long free step cost
// about as much as a short one. Every step is checked before it is taken (the same check verification does, so an
// accepted path needs no second pass; a lazy descent's check is the C-map's, and certify_lazy_path does that pass). The
// network rounds C-obstacle corners off, so where the gradient step collides we take a free step turned away from it by
// the least of 30, 60 and 90 degrees, the one of those that ends lowest on the learned cost-to-go: the descent slides
// along the boundary instead of cutting through it, and glides on along the slide's direction with doubling steps while
// the value keeps falling along it. In 2-D a local minimum beside an obstacle is left by walking the obstacle's
// boundary; a local minimum in free space, in any dimension, from the lowest free point below it on a ring around it.
// Within join_cells of the goal we join it with a straight segment when that is free: the network learned from a grid,
// so its minimum can sit up to about a cell away from the true goal; farther away, a straight segment to the goal that
// the distance field certifies free whole also ends the descent.
// check_budget > 0 ends the descent (not reached) once it has checked that many candidate steps: c2g then repairs
// from the last waypoint.
// lazy: candidate steps and joins are tested on the C-map only (CMap::crosses_free_cells); the path is not certified
// (certify_lazy_path does that).
Descent follow_gradient(const C2GFunction& f, const PlanningScene& scene, const Config& start, const Config& goal,
                        const C2GSettings& set, const Termination& stop, int check_budget, bool lazy) {
  const RobotModel& robot = scene.robot();
  const CMap& m = scene.cmap();
  const CollisionChecker& checker = scene.checker();
  Descent out;
  double cell = std::numeric_limits<double>::infinity(), span = 0;
  for (int j = 0; j < m.dims(); ++j) {
    cell = std::min(cell, m.step(j));
    span += robot.limits()[j].max - robot.limits()[j].min;
  }
  const double h = set.step_cells * cell, longest = std::max(h, set.max_step_cells * cell);
  const int budget = static_cast<int>(set.budget_tours * span / h);
  auto clamp_to_limits = [&](Config q) {
    for (int j = 0; j < robot.dof(); ++j) q[j] = std::clamp(q[j], robot.limits()[j].min, robot.limits()[j].max);
    return q;
  };
  // A step whose end collides cannot be proven free (the certificate keeps kContactTolerance / 2 of clearance all the
  // way), so the configuration test goes first: where the gradient points into an obstacle, as it does along one, it
  // costs a field lookup or one exact distance query instead of the advancement up to the obstacle, and the path is
  // the same.
  int checks = 0;
  auto step_free = [&](const Config& a, const Config& b) {
    ++checks;
    if (lazy) return m.crosses_free_cells(a, b);
    return !checker.in_collision(b) && checker.segment_free(a, b);
  };
  // Where the descent stalls or is blocked in 2-D, walk the boundary (walk_boundary) by steps of 2 h (a C-map cell by
  // default), first on the side whose first step is lower, then on the other, from the same point; a descent escapes
  // at most three times. The bounds keep the walks, which check every step near contact, near the cost of the A*
  // repair they save (measured: docs/benchmarks.md).
  const bool walks = set.boundary_steps > 0 && robot.dof() == 2;
  int escapes = walks ? 3 : 0;
  std::string walk_note;  // why the last escape did not happen, for the message
  auto escape = [&](const Config& from, const Eigen::VectorXd& down, double below) {
    if (escapes == 0) {
      walk_note = walks ? " (beside an obstacle, after both boundary walks of this descent)" : "";
      return Path();
    }
    --escapes;
    const Eigen::VectorXd right(Eigen::Vector2d(down[1], -down[0]));
    const int first = f.value(from + h * right) <= f.value(from - h * right) ? 1 : -1;
    for (int side : {first, -first}) {
      Path walk = walk_boundary(f, robot, from, down, side, 2 * h, set.boundary_steps, below, step_free, stop);
      if (!walk.empty()) return walk;
    }
    walk_note = " (beside an obstacle; walking its boundary " + std::to_string(set.boundary_steps) +
                " steps either way found no lower point)";
    return Path();
  };
  std::vector<Eigen::VectorXd> ring_directions;  // made on the first free-space minimum: most descents have none
  int rings = 2;                                 // free-space minima left this way, at most
  double step = h, stride = 2 * h, glide = 0;
  Eigen::VectorXd along;  // the last slide's direction (glide > 0)
  Config q = start;
  out.path.push_back(q);
  // Of the steps of length `len` from q along `dirs` (clamped to the joint limits), the free one that ends lowest on
  // the learned cost-to-go, among those whose value is below `below` where one is given; checked lowest first, so a
  // low free step costs one check. The slide and the ring escape choose their step this way.
  auto lowest_free = [&](const std::vector<Eigen::VectorXd>& dirs, double len,
                         std::optional<double> below) -> std::optional<std::pair<double, Config>> {
    std::vector<std::pair<double, Config>> options;
    for (const auto& d : dirs) {
      Config c = clamp_to_limits(q + len * d);
      options.emplace_back(f.value(c), std::move(c));
    }
    std::sort(options.begin(), options.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& o : options) {
      if (below && !(o.first < *below)) break;
      if (step_free(q, o.second)) return std::move(o);
    }
    return std::nullopt;
  };
  double best = std::numeric_limits<double>::infinity();
  int since_best = 0;
  Eigen::VectorXd grad;
  for (int k = 0; k < budget; ++k) {
    if (check_budget > 0 && checks >= check_budget) {
      out.why = std::to_string(checks) + " candidate steps checked (repair_after_checks)";
      return out;
    }
    if (stop()) {
      out.stopped = true;
      out.why = stop.reason();
      return out;
    }
    // A certified descent: near the goal any free straight segment joins it; farther away (every fourth step) only
    // one the distance field certifies whole, which costs a few lookups and never an FCL sweep.
    const double to_goal = (q - goal).norm();
    const bool near = to_goal <= set.join_cells * cell;
    // A lazy descent joins the goal wherever the straight segment crosses free cells only (measured against the
    // certified rule: arm3's bent queries 0.177 -> 0.145 ms, planar2's the same, paths 1% shorter).
    if (lazy ? m.crosses_free_cells(q, goal)
             : (near && checker.segment_free(q, goal)) || (!near && k % 4 == 0 && !checker.collides_along(q, goal) &&
                                                           checker.certified_fraction(q, goal) >= 1)) {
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
    const Eigen::VectorXd down = -grad / gn;
    // Goes on from the end of `tail` (checked waypoints) with fresh steps: the last slide's direction is not the
    // tail's.
    auto resume_after = [&](const Path& tail) {
      out.path.insert(out.path.end(), tail.begin(), tail.end());
      q = tail.back();
      since_best = 0;
      step = h;
      stride = h;
      glide = 0;
    };
    // Continues the descent from the end of a boundary walk (escape) that ends below the best value; false where
    // there is none.
    auto escaped = [&] {
      Path walk = escape(q, down, best - 0.05 * h);
      if (walk.empty()) return false;
      resume_after(walk);
      return true;
    };
    // Progress is a new lowest value by a twentieth of a step (along a shortest path it falls by a whole step): a
    // descent creeping over a plateau by rounding-sized gains is a local minimum, and the repair is cheaper than it.
    if (v < best - 0.05 * h) {
      best = v;
      since_best = 0;
    } else if (++since_best > set.stall_steps) {
      // A minimum against an obstacle (its gradient step collides) may be the network's rounding: walk around it.
      const Config ahead = q + h * down;
      const bool beside = !robot.within_limits(ahead) || !step_free(q, ahead);
      if (beside && escaped()) continue;
      if (!beside && rings > 0) {
        // A minimum in free space is the network's error (the true cost-to-go has none): go on from the lowest point
        // below the best value on a ring around it, 2 and then 4 cells away, in every axis and diagonal direction.
        --rings;
        if (ring_directions.empty()) ring_directions = neighbour_directions(robot.dof());
        std::optional<std::pair<double, Config>> low;
        for (double radius : {4 * h, 8 * h}) {
          low = lowest_free(ring_directions, radius, best - 0.05 * h);
          if (low) break;
        }
        if (low) {
          resume_after(Path{low->second});
          best = low->first;
          continue;
        }
      }
      out.why = "local minimum: no progress for " + std::to_string(set.stall_steps) + " steps" +
                (beside      ? walk_note
                 : rings > 0 ? " (in free space; no lower free point 2 or 4 cells around)"
                             : " (in free space, after both ring probes of this descent)");
      return out;
    }
    // Long steps, doubling up to max_step_cells while the learned value still falls along them: the glide along the
    // last slide's direction (a long face costs a few steps instead of one per h), then the stride along the
    // gradient (open space). No rate of fall is asked: along a face turned far from the gradient the value falls
    // slowly, and asking half the shortest-path rate stopped the long steps where they save most (measured:
    // docs/benchmarks.md). Each is checked as the descent's other steps are.
    auto long_step = [&](const Eigen::VectorXd& dir, double* len) {
      const Config far = clamp_to_limits(q + *len * dir);
      if (!(f.value(far) < v) || !step_free(q, far)) return false;
      q = far;
      out.path.push_back(q);
      *len = std::min(longest, 2 * *len);
      return true;
    };
    if (glide > h && step >= h) {
      if (long_step(along, &glide)) continue;
      glide = 0;
    }
    if (stride > h && step >= h) {
      if (long_step(down, &stride)) continue;
      stride = h;
    }
    Config next = clamp_to_limits(q + step * down);
    if (!step_free(q, next)) {
      // Slide: the free step turned least from the gradient (30, then 60, then 90 degrees), the one with the lowest
      // learned value among those turned as much. A step turned by a falls by about cos(a) of a gradient step, so
      // a smaller turn nearly always ends lower; the wider turns are valued only where every smaller one collides
      // (in 3-D a turn has 8 sides: 8 values a step instead of 24).
      bool slid = false;
      for (double degrees : {30.0, 60.0, 90.0}) {
        if (auto low = lowest_free(turned_directions(down, degrees), step, std::nullopt)) {
          next = low->second;
          along = (next - q).normalized();
          slid = true;
          break;
        }
      }
      if (!slid) {
        if (escaped()) continue;
        out.why = "blocked: every step within 90 degrees of the gradient collides" + walk_note;
        return out;
      }
      stride = h;
      glide = std::min(longest, 2 * h);
    } else {
      stride = std::min(longest, 2 * stride);
      glide = 0;
    }
    // Oscillation (coming back to where we were two steps ago) means the steps straddle a valley narrower than
    // them: halve the step, down to a quarter of h, before giving up.
    if (out.path.size() >= 2 && (next - out.path[out.path.size() - 2]).norm() < 0.25 * step) {
      if (step > 0.3 * h) {
        step *= 0.5;
        stride = h;
        continue;
      }
      out.why = "oscillation between two waypoints";
      return out;
    }
    step = std::min(h, 2 * step);
    q = next;
    out.path.push_back(q);
  }
  out.why = "step budget exhausted";
  return out;
}

// The longest prefix of a lazy descent's path that the checker certifies, shortcut: jumps chosen on the C-map
// (shortcut_path's halving, tested by the cells they cross), each then certified by the checker; where one fails, the
// descent's own steps between its ends are certified one by one and shortcut with certified jumps. The prefix ends
// before the first step that fails (its cells were free, the motion is not). Without smoothing the steps are kept.
struct CertifiedPrefix {
  Path path;           // starts at the descent's start; every segment certified
  bool whole = false;  // it ends where the descent ends
};
CertifiedPrefix certify_lazy_path(const PlanningScene& scene, const Path& p, bool smooth) {
  const CollisionChecker& checker = scene.checker();
  const CMap& m = scene.cmap();
  // The steps from..to certified one by one: the last index up to which they are.
  auto step_free = [&](std::size_t k) {
    return !checker.in_collision(p[k + 1]) && checker.segment_free(p[k], p[k + 1]);
  };
  auto free_up_to = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < to; ++k)
      if (!step_free(k)) return k;
    return to;
  };
  auto run = [&](std::size_t from, std::size_t to) {
    return Path(p.begin() + static_cast<std::ptrdiff_t>(from), p.begin() + static_cast<std::ptrdiff_t>(to) + 1);
  };
  CertifiedPrefix out;
  if (!smooth) {
    const std::size_t k = free_up_to(0, p.size() - 1);
    out.path = run(0, k);
    out.whole = k == p.size() - 1;
    return out;
  }
  out.path.push_back(p.front());
  for (std::size_t i = 0; i + 1 < p.size();) {
    std::size_t j = p.size() - 1;
    while (j > i + 1 && !m.crosses_free_cells(p[i], p[j])) j = i + (j - i) / 2;
    if (j == i + 1 ? step_free(i) : !checker.collides_along(p[i], p[j]) && checker.segment_free(p[i], p[j])) {
      out.path.push_back(p[j]);
    } else {
      const std::size_t k = free_up_to(i, j);
      const Path certified = shortcut_path(checker, run(i, k));
      out.path.insert(out.path.end(), certified.begin() + 1, certified.end());
      if (k < j) return out;
    }
    i = j;
  }
  out.whole = true;
  return out;
}

class C2GPlanner : public Planner {
 public:
  C2GPlanner(const std::string& name, const LearnedContext* learned, bool repair, C2GSettings settings)
      : Planner(name), learned_(learned), repair_(repair), settings_(settings) {}
  PlanResult plan(const PlanningScene& scene, const PlanQuery& query) override {
    PlanResult out;
    out.status = Status::kNoSolution;
    if (!learned_) {
      out.status = Status::kBadRequest;
      out.message = name() + " needs a trained model for the " + scene.robot().kind() + " robot";
      return out;
    }
    if (&learned_->scene() != &scene) {
      out.status = Status::kInternalError;
      out.message = name() + " was given the learned context of another scene";
      return out;
    }
    const Config &start = query.start, &goal = query.goal;
    Timer t;
    auto fn = learned_->function(goal, query.stop);
    out.time_ms["network"] = t.ms();
    if (!fn) {
      out.status = Status::kTimeout;
      out.message = std::string(query.stop.reason()) + " while the workspace was being encoded";
      return out;
    }
    // The served planner descends lazily first, as A* searches: candidate steps are tested on the C-map and the path
    // is certified once it reaches the goal, so that rejected candidates cost no certificate and the accepted steps
    // are certified as the few long jumps of their shortcut. Where the lazy descent stalls or a step of it fails its
    // certificate, the certified descent goes on from the end of the certified prefix.
    Path proven{start};
    if (repair_ && settings_.lazy_descent) {
      t.reset();
      Descent lazy =
          follow_gradient(*fn, scene, start, goal, settings_, query.stop, settings_.repair_after_checks, true);
      const double descent_ms = t.ms();
      if (!lazy.stopped) {
        CertifiedPrefix c = certify_lazy_path(scene, lazy.path, query.options.smooth);
        if (c.whole && lazy.reached) {
          out.time_ms["descent"] = descent_ms;
          out.time_ms["certify"] = t.ms() - descent_ms;
          out.trajectory = std::move(c.path);
          out.status = Status::kOk;
          out.verified = true;
          return out;
        }
        proven = std::move(c.path);
      }
      out.time_ms["lazy"] = t.ms();  // the lazy try that was not served
    }
    t.reset();
    // The served planner hands a descent that has checked many candidate steps (slow: near contact every check walks
    // the obstacle) to the repair; c2g-raw follows every descent to its end, to measure the network.
    Descent d = follow_gradient(*fn, scene, proven.back(), goal, settings_, query.stop,
                                repair_ ? settings_.repair_after_checks : 0, false);
    d.path.insert(d.path.begin(), proven.begin(), proven.end() - 1);
    out.time_ms["descent"] = t.ms();
    // Every segment of the descent was checked before it was taken.
    if (d.reached) {
      out.trajectory = std::move(d.path);
      out.status = Status::kOk;
      out.verified = true;
      if (repair_) smooth(scene, query.options, &out);
      return out;
    }
    if (!repair_ || d.stopped) {
      out.trajectory = std::move(d.path);
      out.message = "gradient following stopped: " + d.why;
      if (d.stopped) out.status = Status::kTimeout;
      return out;
    }
    // Keep the verified prefix and let A* finish from its last waypoint (back off if that one cannot snap). The
    // joined path is shortcut once, below, so A* leaves its part as found.
    t.reset();
    for (int keep = static_cast<int>(d.path.size()) - 1; keep >= 0 && !query.stop();
         keep = keep > 8 ? keep - 8 : keep - 1) {
      PlanResult rest =
          lazy_grid_astar(scene, d.path[static_cast<std::size_t>(keep)], goal, false, query.stop, settings_.repair);
      if (rest.status == Status::kTimeout) break;
      if (rest.status != Status::kOk) continue;
      out.trajectory.assign(d.path.begin(), d.path.begin() + keep);
      out.trajectory.insert(out.trajectory.end(), rest.trajectory.begin(), rest.trajectory.end());
      out.status = Status::kOk;
      out.repaired = true;
      out.verified = true;
      out.time_ms["repair"] = t.ms();
      smooth(scene, query.options, &out);
      return out;
    }
    out.time_ms["repair"] = t.ms();
    // The grid has no path (its edges between cell centres can miss a passage a continuous path takes): a complete
    // planner searches for the rest of the budget.
    if (settings_.sampling_fallback && !query.stop()) {
      t.reset();
      PlanResult rest = sampling_plan(scene, SamplingPlanner::kRRTConnect, query);
      out.time_ms["fallback"] = t.ms();
      if (rest.status == Status::kOk) {
        out.trajectory = std::move(rest.trajectory);
        out.status = Status::kOk;
        out.repaired = true;
        out.message = "gradient following and A* repair failed; planned with RRT-Connect";
        return out;
      }
    }
    out.status = query.stop() ? Status::kTimeout : Status::kNoSolution;
    out.message = query.stop() ? "deadline reached while repairing the learned path"
                               : "gradient following failed and neither A* repair nor RRT-Connect found a path";
    return out;
  }

 private:
  // The served planner shortcuts its path as the grid planners do (verified straight jumps); c2g-raw keeps the
  // descent as it is, to measure the network.
  static void smooth(const PlanningScene& scene, const PlanOptions& opt, PlanResult* out) {
    if (!opt.smooth) return;
    Timer t;
    out->trajectory = shortcut_path(scene.checker(), out->trajectory);
    out->time_ms["smooth"] = t.ms();
  }

  const LearnedContext* learned_;
  bool repair_;
  C2GSettings settings_;
};

}  // namespace

std::unique_ptr<Planner> make_c2g_planner(const std::string& name, const LearnedContext* learned, bool repair,
                                          C2GSettings settings) {
  return std::make_unique<C2GPlanner>(name, learned, repair, settings);
}

}  // namespace c2g
