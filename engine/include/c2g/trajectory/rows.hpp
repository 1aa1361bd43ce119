#pragma once
// Paths and timed samples as rows of plain numbers (one row per waypoint or sample), the form the wire, the JSON
// output and Python carry: one conversion for all of them.
#include <vector>

#include "c2g/common/types.hpp"
#include "c2g/trajectory/time_parameterization.hpp"

namespace c2g {

inline std::vector<std::vector<double>> rows_of(const Path& p) {
  std::vector<std::vector<double>> out;
  out.reserve(p.size());
  for (const auto& q : p) out.emplace_back(q.data(), q.data() + q.size());
  return out;
}

inline std::vector<std::vector<double>> rows_of(const SampleRows& m) {
  std::vector<std::vector<double>> out;
  out.reserve(static_cast<std::size_t>(m.rows()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) out.emplace_back(m.row(i).data(), m.row(i).data() + m.cols());
  return out;
}

}  // namespace c2g
