#include "c2g/server/engine_protocol.hpp"

#include "c2g/trajectory/rows.hpp"

namespace c2g::server {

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
  return convert_result<GoalResult>(
      r, [](const Path& p) { return rows_of(p); }, [](const SampleRows& m) { return rows_of(m); });
}

PlanResult to_plan_result(const GoalResult& g) { return convert_result<PlanResult>(g, path_of, samples_of); }

WorkspaceSpec to_spec(const WorkspaceParams& p, const std::string& name) {
  WorkspaceSpec s;
  s.kind = p.kind;
  s.name = name;
  s.params = p;
  zeros_to_defaults(&s.params);
  s.robot = p;
  return s;
}

WorkspaceParams to_params(const WorkspaceSpec& s) {
  WorkspaceParams p;
  static_cast<SourceParams&>(p) = s.params;
  p.kind = s.kind;
  static_cast<RobotSourceParams&>(p) = s.robot;
  return p;
}

}  // namespace c2g::server
