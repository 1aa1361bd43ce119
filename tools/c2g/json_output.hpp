#pragma once
// The contract's JSON form of a plan result (docs/contract.md).
#include <nlohmann/json.hpp>

#include "c2g/planning/planning_scene.hpp"

namespace c2g::tool {

inline nlohmann::json to_json(const PlanResult& r) {
  nlohmann::json j;
  j["status"] = to_string(r.status);
  j["planner"] = r.planner;
  if (!r.message.empty() || r.status != Status::kOk) j["message"] = r.message;
  nlohmann::json traj = nlohmann::json::array();
  for (const auto& q : r.trajectory) traj.push_back(std::vector<double>(q.data(), q.data() + q.size()));
  j["trajectory"] = traj;
  j["length"] = r.length;
  j["verified"] = r.verified;
  j["repaired"] = r.repaired;
  j["time_ms"] = r.time_ms;
  if (r.timed) {
    auto rows = [](const SampleRows& m) {
      nlohmann::json a = nlohmann::json::array();
      for (Eigen::Index i = 0; i < m.rows(); ++i)
        a.push_back(std::vector<double>(m.row(i).data(), m.row(i).data() + m.cols()));
      return a;
    };
    j["timed"] = {{"duration", r.timed->duration},
                  {"t", r.timed->t},
                  {"q", rows(r.timed->q)},
                  {"qd", rows(r.timed->qd)},
                  {"qdd", rows(r.timed->qdd)}};
  }
  return j;
}

}  // namespace c2g::tool
