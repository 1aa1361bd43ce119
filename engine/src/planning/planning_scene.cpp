#include "c2g/planning/planning_scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/common/timer.hpp"
#include "c2g/costtogo/dijkstra.hpp"
#include "c2g/learning/learned_model.hpp"

namespace c2g {

PlanningScene::PlanningScene(std::shared_ptr<const RobotModel> robot, Workspace ws)
    : robot_(std::move(robot)), ws_(std::move(ws)), checker_(std::make_unique<CollisionChecker>(robot_, ws_)) {}

const CMap& PlanningScene::cmap() {
  std::lock_guard<std::mutex> lock(mu_);
  if (!have_cmap_) {
    // The fast builder's table is built once per grid geometry and grows with the grid (measured here: 0.6 s for
    // a 256^2 image, 11 s for an arm3 OctoMap crop of 553 k voxels at 1 cm, 60 s for a 3240^2 image). Past half a
    // million voxels one exact FCL check per C-map cell (0.3 s for arm3) is cheaper than tabulating.
    constexpr std::size_t kFastTableMaxVoxels = 1u << 19;
    cmap_ = ws_.occupied.size() <= kFastTableMaxVoxels ? build_cmap_fast(*robot_, ws_)
                                                       : build_cmap_reference(*robot_, *checker_);
    components_ = connected_components(cmap_);
    have_cmap_ = true;
  }
  return cmap_;
}

const std::vector<int>& PlanningScene::components() {
  cmap();
  return components_;
}

void PlanningScene::set_model(std::shared_ptr<const LearnedModel> model) {
  std::lock_guard<std::mutex> lock(mu_);
  model_ = std::move(model);
  encoding_.reset();
  functions_.clear();
}

std::shared_ptr<const LearnedModel> PlanningScene::model() const { return model_; }

std::shared_ptr<const WorkspaceEncoding> PlanningScene::encoding() {
  const CMap& m = cmap();
  std::lock_guard<std::mutex> lock(mu_);
  if (!encoding_ && model_) encoding_ = model_->encode(m);
  return encoding_;
}

std::shared_ptr<const C2GFunction> PlanningScene::c2g_function(const Config& goal) {
  auto enc = encoding();
  if (!enc) return nullptr;
  std::lock_guard<std::mutex> lock(mu_);
  for (std::size_t i = 0; i < functions_.size(); ++i) {
    if (functions_[i].first.size() == goal.size() && functions_[i].first == goal) {
      auto hit = functions_[i];
      functions_.erase(functions_.begin() + static_cast<long>(i));
      functions_.insert(functions_.begin(), hit);
      return hit.second;
    }
  }
  auto fn = model_->function(*enc, goal);
  functions_.insert(functions_.begin(), {goal, fn});
  constexpr std::size_t kGoalCache = 16;
  if (functions_.size() > kGoalCache) functions_.pop_back();
  return fn;
}

std::size_t PlanningScene::memory_bytes() {
  std::size_t bytes = ws_.occupied.size() + cmap().cells.size() + components_.size() * sizeof(int);
  bytes += checker_->box_count() * 400;  // FCL object + box + tree node, measured order of magnitude
  if (encoding_) bytes += encoding_->memory_bytes();
  return bytes;
}

long PlanningScene::snap_to_free_cell(const Config& q) {
  const CMap& m = cmap();
  const auto home = m.cell_of(q);
  // Candidates: the cell of q and its neighbours up to two cells away, nearest centre first.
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
    if (m.blocked(f)) continue;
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

PlanResult PlanningScene::plan(const PlanRequest& req) {
  Timer total;
  PlanResult res;
  try {
    res = plan_checked(req);
  } catch (const std::exception& e) {
    res = fail(Status::kInternalError, std::string("internal error: ") + e.what());
  }
  if (res.planner.empty()) res.planner = req.planner;
  res.time_ms["total"] = total.ms();
  return res;
}

PlanResult PlanningScene::plan_checked(const PlanRequest& req) {
  PlanResult res;
  {
    auto planner = make_planner(req.planner);
    if (!planner) {
      std::string names;
      for (const auto& n : planner_names()) names += (names.empty() ? "" : ", ") + n;
      return fail(Status::kBadRequest, "unknown planner '" + req.planner + "' (known: " + names + ")");
    }
    std::string msg;
    Status st = check_config(*robot_, req.start, "start", &msg);
    if (st != Status::kOk) return fail(st, msg);
    st = check_config(*robot_, req.goal, "goal", &msg);
    if (st != Status::kOk) return fail(st, msg);
    if (checker_->in_collision(req.start))
      return fail(Status::kStartInCollision, "start " + describe(req.start) + " is in collision");
    if (checker_->in_collision(req.goal))
      return fail(Status::kGoalInCollision, "goal " + describe(req.goal) + " is in collision");

    Timer t;
    cmap();
    res.time_ms["cmap"] = t.ms();
    const long s = snap_to_free_cell(req.start), g = snap_to_free_cell(req.goal);
    if (s < 0 || g < 0)
      return fail(Status::kNoSolution, std::string(s < 0 ? "start" : "goal") +
                                           " has no free C-map cell within two cells reachable by a straight motion");
    if (components_[static_cast<std::size_t>(s)] != components_[static_cast<std::size_t>(g)])
      return fail(Status::kUnreachable, "start and goal lie in different connected components of the free C-map");

    t.reset();
    PlannerOutput out = planner->plan(*this, req.start, req.goal, req.options);
    res.time_ms["plan"] = t.ms();
    for (const auto& [k, v] : out.time_ms) res.time_ms[k] = v;
    res.planner = planner->name();
    res.repaired = out.repaired;
    res.status = out.status;
    res.message = out.message;
    if (out.status == Status::kOk) {
      t.reset();
      if (out.path.size() < 2 || out.path.front() != req.start || out.path.back() != req.goal) {
        res.status = Status::kInternalError;
        res.message = "planner " + res.planner + " returned a path that does not join start and goal exactly";
      } else {
        const int bad = out.verified ? -1 : checker_->first_invalid_segment(out.path);
        res.verified = bad < 0;
        if (!res.verified) {
          res.status = Status::kNoSolution;
          res.message = "the " + res.planner + " path collides on segment " + std::to_string(bad) + " of " +
                        std::to_string(out.path.size() - 1) + " (verification)";
        }
      }
      res.time_ms["verify"] = t.ms();
    }
    res.trajectory = std::move(out.path);
    res.length = path_length(res.trajectory);
  }
  return res;
}

}  // namespace c2g
