#pragma once
// The result of planning one goal, written once for the engine and the protocol. The two differ only in how they
// hold arrays: the engine in Eigen (a Path of configurations, sample matrices), the protocol and the client, which
// have no Eigen, in std::vector rows. Each instantiates this template with its own arrays
// (c2g/planning/planner.hpp, c2g/protocol/types.hpp), and convert_result copies it between the two.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "c2g/params/status.hpp"

namespace c2g {

// A timed trajectory: one row per sample time t (docs/contract.md, "Timing").
template <class Samples>
struct BasicTimed {
  double duration = 0;    // seconds
  std::vector<double> t;  // 0, period, 2 period, ..., duration (the last step may be shorter)
  Samples q, qd, qdd;     // radians, rad/s, rad/s^2 at each t
};

template <class PathT, class Samples>
struct BasicPlanResult {
  Status status = Status::kInternalError;
  std::string message;
  std::string planner;
  PathT trajectory;                          // start ... goal (exact) when ok
  double length = 0;                         // radians
  bool verified = false;                     // every segment passed the scene's checker
  bool repaired = false;                     // the learned path was completed by another search
  std::map<std::string, double> time_ms;     // "total" and phases
  std::optional<BasicTimed<Samples>> timed;  // when timing was asked for and the plan is ok
};

// The same result with other arrays: `path` converts the trajectory, `samples` each of q, qd and qdd.
template <class To, class From, class PathFn, class SamplesFn>
To convert_result(const From& r, PathFn path, SamplesFn samples) {
  To out;
  out.status = r.status;
  out.message = r.message;
  out.planner = r.planner;
  out.trajectory = path(r.trajectory);
  out.length = r.length;
  out.verified = r.verified;
  out.repaired = r.repaired;
  out.time_ms = r.time_ms;
  if (r.timed) {
    out.timed.emplace();
    out.timed->duration = r.timed->duration;
    out.timed->t = r.timed->t;
    out.timed->q = samples(r.timed->q);
    out.timed->qd = samples(r.timed->qd);
    out.timed->qdd = samples(r.timed->qdd);
  }
  return out;
}

}  // namespace c2g
