#pragma once
// The contract's JSON form of a plan result (docs/contract.md).
#include <nlohmann/json.hpp>

#include "c2g/planning/planning_scene.hpp"
#include "c2g/trajectory/rows.hpp"

namespace c2g::tool {

inline nlohmann::json to_json(const PlanResult& r) {
  nlohmann::json j;
  j["status"] = to_string(r.status);
  j["planner"] = r.planner;
  if (!r.message.empty() || r.status != Status::kOk) j["message"] = r.message;
  j["trajectory"] = rows_of(r.trajectory);
  j["length"] = r.length;
  j["verified"] = r.verified;
  j["repaired"] = r.repaired;
  j["time_ms"] = r.time_ms;
  if (r.timed) {
    j["timed"] = {{"duration", r.timed->duration},
                  {"t", r.timed->t},
                  {"q", rows_of(r.timed->q)},
                  {"qd", rows_of(r.timed->qd)},
                  {"qdd", rows_of(r.timed->qdd)}};
  }
  return j;
}

}  // namespace c2g::tool
