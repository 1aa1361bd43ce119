#include "c2g/server/engine_protocol.hpp"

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

GoalResult to_goal_result(const PlanResult& r) {
  GoalResult g;
  g.status = to_wire_status(r.status);
  g.message = r.message;
  g.planner = r.planner;
  g.trajectory.reserve(r.trajectory.size());
  for (const auto& q : r.trajectory) g.trajectory.emplace_back(q.data(), q.data() + q.size());
  g.length = r.length;
  g.verified = r.verified;
  g.repaired = r.repaired;
  g.time_ms = r.time_ms;
  return g;
}

PlanResult to_plan_result(const GoalResult& g) {
  PlanResult r;
  r.status = to_engine_status(g.status);
  r.message = g.message;
  r.planner = g.planner;
  for (const auto& q : g.trajectory)
    r.trajectory.push_back(Eigen::Map<const Config>(q.data(), static_cast<long>(q.size())));
  r.length = g.length;
  r.verified = g.verified;
  r.repaired = g.repaired;
  r.time_ms = g.time_ms;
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
