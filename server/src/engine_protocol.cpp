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
  return t;  // TimingParams is TimingOptions and `enabled`
}

TimingParams to_timing_params(const TimingOptions& t, bool enabled) {
  TimingParams p;
  static_cast<TimingOptions&>(p) = t;
  p.enabled = enabled;
  return p;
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

WorkspaceSpec to_spec(const WorkspaceParams& p, const std::string& name) {
  WorkspaceSpec s;
  s.kind = p.kind;
  s.name = name;
  s.params = p;
  zeros_to_defaults(&s.params);
  s.has_base = p.has_base;
  s.base = Eigen::Vector3d(p.base[0], p.base[1], p.base[2]);
  return s;
}

WorkspaceParams to_params(const WorkspaceSpec& s) {
  WorkspaceParams p;
  static_cast<SourceParams&>(p) = s.params;
  p.kind = s.kind;
  p.has_base = s.has_base;
  p.base = {s.base[0], s.base[1], s.base[2]};
  return p;
}

}  // namespace c2g::server
