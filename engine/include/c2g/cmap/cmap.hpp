#pragma once
// Configuration-space occupancy map over the joint limits. Cell i of joint j is centred at
// min_j + (i + 0.5) * (max_j - min_j) / n_j (docs/contract.md). Joint 0 varies slowest in `cells`.
#include <cstdint>
#include <vector>

#include "c2g/common/types.hpp"
#include "c2g/robot/robot_model.hpp"

namespace c2g {

struct CMap {
  std::vector<int> n;  // cells per joint
  std::vector<JointLimit> limits;
  std::vector<uint8_t> cells;  // 1 = in collision; row-major, joint 0 slowest (NumPy C order)

  int dims() const { return static_cast<int>(n.size()); }
  std::size_t total() const { return cells.size(); }
  double step(int j) const { return (limits[j].max - limits[j].min) / n[j]; }
  Config center(std::size_t flat) const;
  std::size_t flat(const std::vector<int>& idx) const;
  std::vector<int> unflat(std::size_t flat) const;
  // Cell containing q (clamped to the grid, q must be within limits).
  std::vector<int> cell_of(const Config& q) const;
  // Joint j's cell index of the value x (clamped to the grid).
  int index_of(int j, double x) const;
  bool blocked(std::size_t flat) const { return cells[flat] != 0; }
  // Whether every cell that the straight segment from a to b passes (sampled at a quarter of each joint's cell, both
  // ends included) is free. A filter, not a proof: a free cell's centre is free, not all of it.
  bool crosses_free_cells(const Config& a, const Config& b) const;
  double free_fraction() const;
};

CMap empty_cmap(const RobotModel& robot);

}  // namespace c2g
