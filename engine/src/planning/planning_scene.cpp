#include "c2g/planning/planning_scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/common/timer.hpp"
#include "c2g/costtogo/dijkstra.hpp"
#include "c2g/planning/planners.hpp"
#include "c2g/trajectory/verified_timing.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g {

PlanningScene::PlanningScene(std::shared_ptr<const RobotModel> robot, Workspace ws, std::shared_ptr<CMapTables> tables)
    : robot_(std::move(robot)),
      ws_(std::move(ws)),
      checker_(std::make_unique<CollisionChecker>(robot_, ws_)),
      tables_(std::move(tables)) {}

PlanningScene::PlanningScene(PlacedWorkspace placed, std::shared_ptr<CMapTables> tables)
    : PlanningScene(std::move(placed.robot), std::move(placed.workspace), std::move(tables)) {}

bool PlanningScene::build_cmap_locked(const StopCheck& stop) const {
  if (have_cmap_) return true;
  // The fast builder's table is built once per grid geometry and grows with the grid (measured here: 0.6 s for
  // a 256^2 image, 11 s for an arm3 OctoMap crop of 553 k voxels at 1 cm, 60 s for a 3240^2 image). Past half a
  // million voxels one exact FCL check per C-map cell (0.3 s for arm3) is cheaper than tabulating.
  constexpr std::size_t kFastTableMaxVoxels = 1u << 19;
  CMap m = ws_.occupied.size() <= kFastTableMaxVoxels ? build_cmap_fast(*robot_, ws_, tables_.get(), stop)
                                                      : build_cmap_reference(*robot_, *checker_);
  if (m.cells.empty()) return false;
  std::vector<int> components = connected_components(m, stop);
  if (components.empty()) return false;
  cmap_ = std::move(m);
  components_ = std::move(components);
  have_cmap_ = true;
  return true;
}

bool PlanningScene::prepare(const StopCheck& stop) const {
  std::lock_guard<std::mutex> lock(mu_);
  return build_cmap_locked(stop);
}

const CMap& PlanningScene::cmap() const {
  std::lock_guard<std::mutex> lock(mu_);
  build_cmap_locked({});
  return cmap_;
}

const std::vector<int>& PlanningScene::components() const {
  cmap();
  return components_;
}

const std::vector<int>* PlanningScene::proven_components(const StopCheck& stop) const {
  std::lock_guard<std::mutex> lock(mu_);
  if (!build_cmap_locked(stop)) return nullptr;
  if (!have_proof_) {
    // Only cells whose centre collides can be blocked throughout; a free centre is a free configuration.
    CMap conservative = cmap_;
    Eigen::VectorXd half(cmap_.dims());
    for (int j = 0; j < cmap_.dims(); ++j) half[j] = 0.5 * cmap_.step(j);
    for (std::size_t c = 0; c < conservative.total(); ++c) {
      if ((c & 63) == 0 && stop && stop()) return nullptr;
      if (conservative.cells[c]) conservative.cells[c] = checker_->collides_throughout(cmap_.center(c), half) ? 1 : 0;
    }
    std::vector<int> proven = connected_components(conservative, stop);
    if (proven.empty()) return nullptr;
    proven_ = std::move(proven);
    have_proof_ = true;
  }
  return &proven_;
}

std::size_t PlanningScene::memory_bytes() const {
  const CMap& m = cmap();
  std::lock_guard<std::mutex> lock(mu_);
  std::size_t bytes = ws_.occupied.size() + m.cells.size() + (components_.size() + proven_.size()) * sizeof(int);
  return bytes + checker_->memory_bytes();
}

long PlanningScene::snap_to_free_cell(const Config& q) const {
  const CMap& m = cmap();
  const auto home = m.cell_of(q);
  // The nearest centre is the one of q's own cell (per axis, the grid's centres are nearest within their cell): most
  // snaps end there without valuing the neighbours.
  const std::size_t own = m.flat(home);
  if (!m.blocked(own) && checker_->segment_free(q, m.center(own))) return static_cast<long>(own);
  // Candidates: the neighbours of q's cell up to two cells away (its own was tried), nearest centre first.
  std::vector<std::pair<double, std::size_t>> cand;
  const int d = m.dims();
  const int span = 5;
  int total = 1;
  for (int j = 0; j < d; ++j) total *= span;
  std::vector<int> idx(d);
  for (int code = 0; code < total; ++code) {
    int c = code;
    bool ok = true;
    for (int j = 0; j < d; ++j) {
      idx[j] = home[j] + c % span - span / 2;
      c /= span;
      ok = ok && idx[j] >= 0 && idx[j] < m.n[j];
    }
    if (!ok) continue;
    const std::size_t f = m.flat(idx);
    if (f == own || m.blocked(f)) continue;
    cand.push_back({(m.center(f) - q).norm(), f});
  }
  std::sort(cand.begin(), cand.end());
  for (const auto& [dist, f] : cand)
    if (checker_->segment_free(q, m.center(f))) return static_cast<long>(f);
  return -1;
}

namespace {

std::string describe(const Config& q) {
  std::ostringstream s;
  s << "[";
  for (int i = 0; i < q.size(); ++i) s << (i ? ", " : "") << q[i];
  s << "]";
  return s.str();
}

PlanResult fail(Status status, std::string message) {
  PlanResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

// Checks one endpoint of a query: joint count, finiteness, limits. Returns kOk when usable.
Status check_config(const RobotModel& robot, const Config& q, const char* what, std::string* msg) {
  if (q.size() != robot.dof()) {
    *msg = std::string(what) + " has " + std::to_string(q.size()) + " joints, the " + robot.kind() + " robot has " +
           std::to_string(robot.dof());
    return Status::kBadRequest;
  }
  for (int j = 0; j < q.size(); ++j) {
    if (!std::isfinite(q[j])) {
      *msg = std::string(what) + " joint " + std::to_string(j) + " is not a finite number";
      return Status::kBadRequest;
    }
    const auto& l = robot.limits()[j];
    if (q[j] < l.min || q[j] > l.max) {
      std::ostringstream s;
      s << what << " joint " << j << " = " << q[j] << " is outside its limits [" << l.min << ", " << l.max << "]";
      *msg = s.str();
      return Status::kOutOfLimits;
    }
  }
  return Status::kOk;
}

}  // namespace

PlanResult PlanningScene::plan(const PlanRequest& req, const LearnedContext* learned) const {
  std::unique_ptr<Planner> planner;
  try {
    planner = make_planner(req.planner, learned, req.settings);
  } catch (const InputError& e) {
    PlanResult r = fail(Status::kBadRequest, e.what());
    r.planner = req.planner;
    r.time_ms["total"] = 0;
    return r;
  }
  if (!planner) {
    std::string names;
    for (const auto& n : planner_names()) names += (names.empty() ? "" : ", ") + n;
    PlanResult r = fail(Status::kBadRequest, "unknown planner '" + req.planner + "' (known: " + names + ")");
    r.planner = req.planner;
    r.time_ms["total"] = 0;
    return r;
  }
  return plan_with(*planner, req);
}

PlanResult PlanningScene::plan_with(Planner& planner, const PlanRequest& req) const {
  Timer total;
  const Termination stop(req.options);
  PlanResult res;
  try {
    res = plan_checked(planner, req, stop);
  } catch (const std::exception& e) {
    res = fail(Status::kInternalError, std::string("internal error: ") + e.what());
  }
  res.planner = planner.name();
  res.time_ms["total"] = total.ms();
  return res;
}

PlanResult PlanningScene::plan_checked(Planner& planner, const PlanRequest& req, const Termination& stop) const {
  std::string msg;
  if (req.options.timing) {
    try {
      timing_rates(*robot_, req.options.timing_options);  // bad options or a robot without limits: before planning
    } catch (const InputError& e) {
      return fail(Status::kBadRequest, e.what());
    }
  }
  Status st = check_config(*robot_, req.start, "start", &msg);
  if (st != Status::kOk) return fail(st, msg);
  st = check_config(*robot_, req.goal, "goal", &msg);
  if (st != Status::kOk) return fail(st, msg);
  if (checker_->in_collision(req.start))
    return fail(Status::kStartInCollision, "start " + describe(req.start) + " is in collision");
  if (checker_->in_collision(req.goal))
    return fail(Status::kGoalInCollision, "goal " + describe(req.goal) + " is in collision");

  Timer t;
  if (!prepare(stop)) {
    PlanResult r = fail(Status::kTimeout,
                        std::string(stop.reason()) + " while the workspace's C-map was being built (its first plan)");
    r.time_ms["cmap"] = t.ms();
    return r;
  }
  const CMap& m = cmap();
  std::map<std::string, double> phases{{"cmap", t.ms()}};
  const long s = snap_to_free_cell(req.start), g = snap_to_free_cell(req.goal);
  const PlanQuery query{req.start, req.goal, req.options, stop};
  PlanResult out;
  if (s < 0 || g < 0 || components_[static_cast<std::size_t>(s)] != components_[static_cast<std::size_t>(g)]) {
    // The centre-state grid cannot join them. Either no motion exists (proven) or a passage narrower than a cell
    // does: then a continuous planner searches within the deadline.
    t.reset();
    const auto* proof = proven_components(stop);
    phases["proof"] = t.ms();
    if (!proof) {
      PlanResult r =
          fail(Status::kTimeout, std::string(stop.reason()) + " while proving whether start and goal are connected");
      r.time_ms = phases;
      return r;
    }
    const auto& proven = *proof;
    const int ps = proven[m.flat(m.cell_of(req.start))], pg = proven[m.flat(m.cell_of(req.goal))];
    if (ps >= 0 && pg >= 0 && ps != pg) {
      PlanResult r = fail(Status::kUnreachable,
                          "start and goal are in different components of the free C-map, proven at the C-map's "
                          "resolution: every motion between them would cross a cell in which the robot collides "
                          "everywhere");
      r.time_ms = phases;
      return r;
    }
    t.reset();
    out = sampling_plan(*this, SamplingPlanner::kRRTConnect, query);
    phases["fallback"] = t.ms();
    const std::string why = s < 0 || g < 0 ? "the start or goal has no free C-map cell within two cells"
                                           : "start and goal are not joined through free C-map cell centres";
    out.message = why + " (not proven unreachable): " +
                  (out.status == Status::kOk ? std::string("planned with RRT-Connect") : out.message);
  } else {
    t.reset();
    out = planner.plan(*this, query);
    phases["plan"] = t.ms();
  }
  for (const auto& [k, v] : phases) out.time_ms[k] = v;
  if (out.status == Status::kOk) {
    t.reset();
    if (out.trajectory.size() < 2 || out.trajectory.front() != req.start || out.trajectory.back() != req.goal) {
      out.status = Status::kInternalError;
      out.message = "planner " + planner.name() + " returned a path that does not join start and goal exactly";
    } else {
      const int bad = out.verified ? -1 : checker_->first_invalid_segment(out.trajectory);
      out.verified = bad < 0;
      if (!out.verified) {
        out.status = Status::kNoSolution;
        out.message = "the " + planner.name() + " path collides on segment " + std::to_string(bad) + " of " +
                      std::to_string(out.trajectory.size() - 1) + " (verification)";
      }
    }
    out.time_ms["verify"] = t.ms();
    if (out.status == Status::kOk && req.options.timing) {
      t.reset();
      try {
        const VerifiedTiming vt = time_verified_path(out.trajectory, *checker_, req.options.timing_options);
        out.timed = vt.timed;
        if (vt.blends_tightened)
          out.message += (out.message.empty() ? "" : "; ") + std::to_string(vt.blends_tightened) +
                         " blend(s) tightened to pass the collision check, " + std::to_string(vt.corners_stopped) +
                         " corner(s) stopped at";
      } catch (const InputError& e) {
        out.status = Status::kBadRequest;
        out.message = e.what();
      }
      out.time_ms["timing"] = t.ms();
    }
  } else {
    out.verified = false;
  }
  out.length = path_length(out.trajectory);
  return out;
}

}  // namespace c2g
