#pragma once
// Engine types <-> the protocol's plain types (c2g/protocol/types.hpp), both ways, in one place: the server turns
// uploads into workspace specs and plan results into goal results; the tool's remote backend goes the other way.
#include "c2g/common/status.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/protocol/types.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g::server {

TimingOptions to_timing_options(const TimingParams& t);
TimingParams to_timing_params(const TimingOptions& t, bool enabled);

// One result type with two kinds of arrays (c2g/params/plan_result.hpp): Eigen here, rows there.
GoalResult to_goal_result(const PlanResult& r);
PlanResult to_plan_result(const GoalResult& g);

// The spec of `params` (zeros are the engine's defaults here too: pass canonical_params() to be sure).
WorkspaceSpec to_spec(const WorkspaceParams& params, const std::string& name);
WorkspaceParams to_params(const WorkspaceSpec& spec);

}  // namespace c2g::server
