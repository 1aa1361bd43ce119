#include "c2g/server/engine_protocol.hpp"

#include "c2g/trajectory/rows.hpp"

namespace c2g::server {

WireStatus to_wire_status(Status s) {
  WireStatus w = WireStatus::STATUS_INTERNAL_ERROR;
  wire_status_from_name(to_string(s), &w);
  return w;
}

Status to_engine_status(WireStatus s) {
  Status e = Status::kInternalError;
  status_from_string(wire_status_name(s), &e);
  return e;
}

TimingOptions to_timing_options(const TimingParams& t) {
  return {t.velocity_scaling, t.acceleration_scaling, t.sample_period, t.path_tolerance};
}

TimingParams to_timing_params(const TimingOptions& t, bool enabled) {
  return {enabled, t.velocity_scaling, t.acceleration_scaling, t.sample_period, t.path_tolerance};
}

namespace {
SampleRows samples_of(const std::vector<std::vector<double>>& rows) {
  SampleRows m(static_cast<Eigen::Index>(rows.size()), rows.empty() ? 0 : static_cast<Eigen::Index>(rows[0].size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size() && static_cast<Eigen::Index>(j) < m.cols(); ++j)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j];
  return m;
}
Path path_of(const std::vector<std::vector<double>>& rows) {
  Path out;
  out.reserve(rows.size());
  for (const auto& q : rows) out.push_back(Eigen::Map<const Config>(q.data(), static_cast<long>(q.size())));
  return out;
}
}  // namespace

GoalResult to_goal_result(const PlanResult& r) {
  GoalResult g;
  g.status = to_wire_status(r.status);
  g.message = r.message;
  g.planner = r.planner;
  g.trajectory = rows_of(r.trajectory);
  g.length = r.length;
  g.verified = r.verified;
  g.repaired = r.repaired;
  g.time_ms = r.time_ms;
  if (r.timed)
    g.timed =
        TimedSamples{r.timed->duration, r.timed->t, rows_of(r.timed->q), rows_of(r.timed->qd), rows_of(r.timed->qdd)};
  return g;
}

PlanResult to_plan_result(const GoalResult& g) {
  PlanResult r;
  r.status = to_engine_status(g.status);
  r.message = g.message;
  r.planner = g.planner;
  r.trajectory = path_of(g.trajectory);
  r.length = g.length;
  r.verified = g.verified;
  r.repaired = g.repaired;
  r.time_ms = g.time_ms;
  if (g.timed)
    r.timed = TimedTrajectory{g.timed->duration, g.timed->t, samples_of(g.timed->q), samples_of(g.timed->qd),
                              samples_of(g.timed->qdd)};
  return r;
}

namespace {
Eigen::Vector3d vec3(const std::array<double, 3>& a) { return Eigen::Vector3d(a[0], a[1], a[2]); }
std::array<double, 3> arr3(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }
}  // namespace

WorkspaceSpec to_spec(const WorkspaceParams& p, const std::string& name) {
  WorkspaceSpec s;
  s.kind = p.kind;
  s.name = name;
  if (p.mpp != 0) s.image.mpp = p.mpp;
  if (p.threshold != 0) s.image.threshold = p.threshold;
  s.image.extrude = p.extrude;
  s.depth.fx = p.fx;
  s.depth.fy = p.fy;
  s.depth.cx = p.cx;
  s.depth.cy = p.cy;
  s.depth.cam_pos = vec3(p.cam_pos);
  s.depth.cam_rpy = vec3(p.cam_rpy);
  if (p.depth_resolution != 0) s.depth.resolution = p.depth_resolution;
  if (p.max_range != 0) s.depth.max_range = p.max_range;
  s.has_base = p.has_base;
  s.base = vec3(p.base);
  return s;
}

WorkspaceParams to_params(const WorkspaceSpec& s) {
  WorkspaceParams p;
  p.kind = s.kind;
  p.mpp = s.image.mpp;
  p.threshold = s.image.threshold;
  p.extrude = s.image.extrude;
  p.fx = s.depth.fx;
  p.fy = s.depth.fy;
  p.cx = s.depth.cx;
  p.cy = s.depth.cy;
  p.cam_pos = arr3(s.depth.cam_pos);
  p.cam_rpy = arr3(s.depth.cam_rpy);
  p.depth_resolution = s.depth.resolution;
  p.max_range = s.depth.max_range;
  p.has_base = s.has_base;
  p.base = arr3(s.base);
  return p;
}

}  // namespace c2g::server
