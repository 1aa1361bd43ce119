// Dijkstra against hand-checked grids, connected components (against a flood fill), and interpolation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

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

// Flood fill over all 3^d - 1 neighbours with per-axis bounds checks, labels in the order of each component's first
// cell: the independent answer for the run-based labelling.
std::vector<int> flood_fill_labels(const CMap& m) {
  std::vector<int> label(m.total(), -1);
  int next = 0;
  for (std::size_t s = 0; s < m.total(); ++s) {
    if (m.blocked(s) || label[s] >= 0) continue;
    std::vector<std::size_t> stack{s};
    label[s] = next;
    while (!stack.empty()) {
      const std::vector<int> c = m.unflat(stack.back());
      stack.pop_back();
      const int d = m.dims(), count = d == 2 ? 9 : 27;
      for (int code = 0; code < count; ++code) {
        std::vector<int> v = c;
        bool in = true;
        for (int j = 0, rest = code; j < d; ++j, rest /= 3) {
          v[static_cast<std::size_t>(j)] += rest % 3 - 1;
          in = in && v[static_cast<std::size_t>(j)] >= 0 &&
               v[static_cast<std::size_t>(j)] < m.n[static_cast<std::size_t>(j)];
        }
        if (!in) continue;
        const std::size_t f = m.flat(v);
        if (m.blocked(f) || label[f] >= 0) continue;
        label[f] = next;
        stack.push_back(f);
      }
    }
    ++next;
  }
  return label;
}

TEST(Components, EqualAFloodFillOnRandomGrids) {
  std::mt19937_64 rng(23);
  int grids = 0, many = 0;
  for (const std::vector<int>& n :
       {std::vector<int>{1, 1}, std::vector<int>{1, 9}, std::vector<int>{13, 7}, std::vector<int>{40, 33},
        std::vector<int>{1, 1, 1}, std::vector<int>{2, 9, 1}, std::vector<int>{7, 5, 11}, std::vector<int>{16, 16, 16}})
    for (double density : {0.0, 0.3, 0.55, 0.7, 1.0})
      for (int rep = 0; rep < 3; ++rep) {
        CMap m;
        m.n = n;
        std::size_t total = 1;
        for (int c : n) {
          m.limits.push_back({0, static_cast<double>(c)});
          total *= static_cast<std::size_t>(c);
        }
        std::bernoulli_distribution occupied(density);
        m.cells.resize(total);
        for (auto& c : m.cells) c = occupied(rng) ? 1 : 0;
        const auto expected = flood_fill_labels(m);
        EXPECT_EQ(connected_components(m), expected) << n.size() << "-D grid, density " << density;
        ++grids;
        many += *std::max_element(expected.begin(), expected.end()) >= 5;
      }
  EXPECT_GE(many, 8) << "the grids should split into many components";
  EXPECT_EQ(grids, 120);
}

TEST(Interpolation, ExactAtCentresAndLinearBetween) {
  const CMap m = grid(4, 4, 1.0);
  const CostField f = dijkstra(m, m.flat({0, 0}));
  EXPECT_FLOAT_EQ(interpolate_cost(m, f, (Config(2) << 0.5, 2.5).finished()), 2.0f);
  EXPECT_FLOAT_EQ(interpolate_cost(m, f, (Config(2) << 0.5, 2.0).finished()), 1.5f);
}

}  // namespace
}  // namespace c2g
