// Dijkstra against hand-checked grids, connected components, and interpolation.
#include <gtest/gtest.h>

#include <cmath>

#include "c2g/costtogo/dijkstra.hpp"

namespace c2g {
namespace {

CMap grid(int n0, int n1, double step) {
  CMap m;
  m.n = {n0, n1};
  m.limits = {{0, n0 * step}, {0, n1 * step}};
  m.cells.assign(static_cast<std::size_t>(n0) * n1, 0);
  return m;
}

TEST(Dijkstra, OpenGridCostsAreOctileDistances) {
  const CMap m = grid(4, 4, 0.5);
  const CostField f = dijkstra(m, m.flat({0, 0}));
  // Octile distance: min(dx, dy) diagonal steps + |dx - dy| straight steps, each scaled by the cell size.
  EXPECT_FLOAT_EQ(f.cost[m.flat({0, 0})], 0.0f);
  EXPECT_FLOAT_EQ(f.cost[m.flat({3, 3})], static_cast<float>(3 * std::sqrt(2.0) * 0.5));
  EXPECT_FLOAT_EQ(f.cost[m.flat({3, 1})], static_cast<float>((std::sqrt(2.0) + 2) * 0.5));
  EXPECT_FLOAT_EQ(f.cost[m.flat({0, 2})], 1.0f);
}

TEST(Dijkstra, WallForcesTheDetourComputedByHand) {
  // 5 x 3 grid, goal at (0, 0); a wall at i = 2 for j = 0, 1 leaves a gap at j = 2.
  CMap m = grid(5, 3, 1.0);
  m.cells[m.flat({2, 0})] = 1;
  m.cells[m.flat({2, 1})] = 1;
  const CostField f = dijkstra(m, m.flat({0, 0}));
  // (0,0) -> (1,1) diagonal, -> (2,2) diagonal, -> (3,1) diagonal, -> (4,0) diagonal: 4 sqrt 2.
  EXPECT_FLOAT_EQ(f.cost[m.flat({4, 0})], static_cast<float>(4 * std::sqrt(2.0)));
  EXPECT_FLOAT_EQ(f.cost[m.flat({2, 2})], static_cast<float>(2 * std::sqrt(2.0)));
  EXPECT_TRUE(std::isinf(f.cost[m.flat({2, 0})]));
}

TEST(Dijkstra, ThreeDimensionsUse26Neighbours) {
  CMap m;
  m.n = {3, 3, 3};
  m.limits = {{0, 3}, {0, 3}, {0, 3}};
  m.cells.assign(27, 0);
  const CostField f = dijkstra(m, m.flat({0, 0, 0}));
  EXPECT_FLOAT_EQ(f.cost[m.flat({2, 2, 2})], static_cast<float>(2 * std::sqrt(3.0)));
  EXPECT_FLOAT_EQ(f.cost[m.flat({2, 1, 0})], static_cast<float>(std::sqrt(2.0) + 1));
}

TEST(Components, SeparatedRegionsGetDifferentLabels) {
  CMap m = grid(5, 3, 1.0);
  for (int j = 0; j < 3; ++j) m.cells[m.flat({2, j})] = 1;
  const auto label = connected_components(m);
  EXPECT_EQ(label[m.flat({0, 0})], label[m.flat({1, 2})]);
  EXPECT_NE(label[m.flat({0, 0})], label[m.flat({4, 0})]);
  EXPECT_EQ(label[m.flat({2, 1})], -1);
  const CostField f = dijkstra(m, m.flat({0, 0}));
  EXPECT_TRUE(std::isinf(f.cost[m.flat({4, 0})]));
}

TEST(Interpolation, ExactAtCentresAndLinearBetween) {
  const CMap m = grid(4, 4, 1.0);
  const CostField f = dijkstra(m, m.flat({0, 0}));
  EXPECT_FLOAT_EQ(interpolate_cost(m, f, (Config(2) << 0.5, 2.5).finished()), 2.0f);
  EXPECT_FLOAT_EQ(interpolate_cost(m, f, (Config(2) << 0.5, 2.0).finished()), 1.5f);
}

}  // namespace
}  // namespace c2g
