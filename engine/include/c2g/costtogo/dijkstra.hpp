#pragma once
// Exact grid cost-to-go: Dijkstra from a goal cell over the free C-map, 8-connected (2D) / 26-connected (3D),
// edge cost = Euclidean joint-space distance between cell centres.
#include <limits>
#include <vector>

#include "c2g/cmap/cmap.hpp"

namespace c2g {

constexpr float kUnreachableCost = std::numeric_limits<float>::infinity();

struct CostField {
  std::vector<float> cost;  // per cell; infinity for blocked or disconnected cells
  std::vector<int> n;
};

// Neighbour offsets (flat index deltas are not used: grids are not wrapped) for 2D or 3D.
std::vector<std::vector<int>> neighbour_offsets(int dims);

CostField dijkstra(const CMap& cmap, std::size_t goal_cell);
// The same with a per-cell weight: an edge costs its length times the mean weight of its two cells.
CostField dijkstra_weighted(const CMap& cmap, std::size_t goal_cell, const std::vector<float>* cell_weight);

// Connected components of the free cells (same connectivity); blocked cells get -1.
std::vector<int> connected_components(const CMap& cmap);

// Cost-to-go at an arbitrary configuration by multilinear interpolation of finite neighbours (training labels).
float interpolate_cost(const CMap& cmap, const CostField& field, const Config& q);

}  // namespace c2g
