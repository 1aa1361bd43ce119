#pragma once
// Exact grid cost-to-go: Dijkstra from a goal cell over the free C-map, 8-connected (2D) / 26-connected (3D),
// edge cost = Euclidean joint-space distance between cell centres.
#include <array>
#include <limits>
#include <vector>

#include "c2g/cmap/cmap.hpp"

namespace c2g {

constexpr float kUnreachableCost = std::numeric_limits<float>::infinity();

struct CostField {
  std::vector<float> cost;  // per cell; infinity for blocked or disconnected cells
  std::vector<int> n;
};

// The 8 (2D) or 26 (3D) neighbours of a C-map cell, as flat indices with the joint-space length of the step.
// Grids are not wrapped: steps that leave the grid are skipped. Shared by every search over the C-map.
class GridNeighbours {
 public:
  explicit GridNeighbours(const CMap& m);
  // Calls f(neighbour, step_length) for each neighbour of `cell` inside the grid.
  template <typename F>
  void for_each(std::size_t cell, F&& f) const {
    int c[3] = {0, 0, 0};
    std::size_t rest = cell;
    for (int j = dims_ - 1; j >= 0; --j) {
      c[j] = static_cast<int>(rest % static_cast<std::size_t>(n_[j]));
      rest /= static_cast<std::size_t>(n_[j]);
    }
    bool interior = true;  // most cells: every neighbour exists, no per-axis checks
    for (int j = 0; j < dims_; ++j) interior = interior && c[j] > 0 && c[j] < n_[j] - 1;
    if (interior) {
      for (std::size_t k = 0; k < delta_.size(); ++k)
        f(static_cast<std::size_t>(static_cast<long>(cell) + delta_[k]), length_[k]);
      return;
    }
    for (std::size_t k = 0; k < delta_.size(); ++k) {
      bool in = true;
      for (int j = 0; j < dims_ && in; ++j) {
        const int v = c[j] + move_[k][j];
        in = v >= 0 && v < n_[j];
      }
      if (in) f(static_cast<std::size_t>(static_cast<long>(cell) + delta_[k]), length_[k]);
    }
  }

 private:
  int dims_;
  std::vector<int> n_;
  std::vector<long> delta_;
  std::vector<float> length_;
  std::vector<std::array<int, 3>> move_;
};

CostField dijkstra(const CMap& cmap, std::size_t goal_cell);
// The same with a per-cell weight: an edge costs its length times the mean weight of its two cells.
CostField dijkstra_weighted(const CMap& cmap, std::size_t goal_cell, const std::vector<float>* cell_weight);

// Connected components of the free cells (same connectivity); blocked cells get -1. Empty when `stop` fired.
std::vector<int> connected_components(const CMap& cmap, const StopCheck& stop = {});

// Cost-to-go at an arbitrary configuration by multilinear interpolation of finite neighbours (training labels).
float interpolate_cost(const CMap& cmap, const CostField& field, const Config& q);

}  // namespace c2g
