#include "c2g/costtogo/dijkstra.hpp"

#include <array>
#include <cmath>
#include <queue>

namespace c2g {

GridNeighbours::GridNeighbours(const CMap& m) : dims_(m.dims()), n_(m.n) {
  int total = 1;
  for (int d = 0; d < dims_; ++d) total *= 3;
  for (int code = 0; code < total; ++code) {
    std::array<int, 3> o{0, 0, 0};
    int c = code;
    bool zero = true;
    long delta = 0;
    double len2 = 0;
    for (int j = 0; j < dims_; ++j) {
      o[j] = c % 3 - 1;
      c /= 3;
      zero = zero && o[j] == 0;
    }
    if (zero) continue;
    for (int j = 0; j < dims_; ++j) {
      delta = delta * n_[j] + o[j];
      len2 += (o[j] * m.step(j)) * (o[j] * m.step(j));
    }
    move_.push_back(o);
    delta_.push_back(delta);
    length_.push_back(static_cast<float>(std::sqrt(len2)));
  }
}

CostField dijkstra(const CMap& m, std::size_t goal) { return dijkstra_weighted(m, goal, nullptr); }

CostField dijkstra_weighted(const CMap& m, std::size_t goal, const std::vector<float>* weight) {
  CostField field;
  field.n = m.n;
  field.cost.assign(m.total(), kUnreachableCost);
  if (goal >= m.total() || m.blocked(goal)) return field;
  const GridNeighbours neighbours(m);
  using Item = std::pair<float, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  field.cost[goal] = 0;
  open.push({0.0f, goal});
  while (!open.empty()) {
    const auto [c, u] = open.top();
    open.pop();
    if (c > field.cost[u]) continue;
    neighbours.for_each(u, [&, c = c, u = u](std::size_t v, float length) {
      if (m.blocked(v)) return;
      const float nc = c + length * (weight ? 0.5f * ((*weight)[u] + (*weight)[v]) : 1.0f);
      if (nc < field.cost[v]) {
        field.cost[v] = nc;
        open.push({nc, v});
      }
    });
  }
  return field;
}

// Runs of free cells along the last axis, joined by union-find: a run touches a run of one of the rows before it (4
// rows in 3-D, 1 in 2-D) when their cells overlap or are diagonal neighbours. A component's root is its first run, so
// the labels number the components in the order of their first cells. A row costs its runs, where a flood fill visits
// all 26 neighbours of every cell.
std::vector<int> connected_components(const CMap& m, const StopCheck& stop) {
  const int d = m.dims();
  std::array<int, 3> n{1, 1, 1};  // the grid as 3-D, missing leading axes of extent 1
  for (int j = 0; j < d; ++j) n[static_cast<std::size_t>(3 - d + j)] = m.n[static_cast<std::size_t>(j)];
  const int rows = n[0] * n[1], len = n[2];
  struct Run {
    int begin, end;  // cells [begin, end) of the row
  };
  std::vector<Run> runs;
  std::vector<int> first(static_cast<std::size_t>(rows) + 1);  // runs of row r: [first[r], first[r + 1])
  for (int r = 0; r < rows; ++r) {
    first[static_cast<std::size_t>(r)] = static_cast<int>(runs.size());
    const std::size_t base = static_cast<std::size_t>(r) * static_cast<std::size_t>(len);
    for (int k = 0; k < len;) {
      if (m.blocked(base + static_cast<std::size_t>(k))) {
        ++k;
        continue;
      }
      const int begin = k;
      while (k < len && !m.blocked(base + static_cast<std::size_t>(k))) ++k;
      runs.push_back({begin, k});
    }
  }
  first[static_cast<std::size_t>(rows)] = static_cast<int>(runs.size());
  std::vector<int> parent(runs.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  auto find = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      const int up = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      parent[static_cast<std::size_t>(x)] = up;  // path halving
      x = up;
    }
    return x;
  };
  auto join = [&](int x, int y) {
    const int a = find(x), b = find(y);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  };
  for (int i0 = 0; i0 < n[0]; ++i0) {
    if (stop && stop()) return {};
    for (int i1 = 0; i1 < n[1]; ++i1) {
      const int r = i0 * n[1] + i1;
      for (const auto& [o0, o1] : {std::pair{-1, -1}, std::pair{-1, 0}, std::pair{-1, 1}, std::pair{0, -1}}) {
        const int u0 = i0 + o0, u1 = i1 + o1;
        if (u0 < 0 || u1 < 0 || u1 >= n[1]) continue;
        const int q = u0 * n[1] + u1;
        // Two sorted lists of runs: advance the one that ends first.
        int a = first[static_cast<std::size_t>(r)], b = first[static_cast<std::size_t>(q)];
        while (a < first[static_cast<std::size_t>(r) + 1] && b < first[static_cast<std::size_t>(q) + 1]) {
          const Run &x = runs[static_cast<std::size_t>(a)], &y = runs[static_cast<std::size_t>(b)];
          if (y.begin <= x.end && x.begin <= y.end) join(a, b);  // overlapping or diagonal: within one cell
          if (x.end < y.end)
            ++a;
          else
            ++b;
        }
      }
    }
  }
  std::vector<int> label(m.total(), -1), component(runs.size());
  int next = 0;
  for (int r = 0; r < rows; ++r)
    for (int i = first[static_cast<std::size_t>(r)]; i < first[static_cast<std::size_t>(r) + 1]; ++i) {
      const int root = find(i);
      component[static_cast<std::size_t>(i)] = root == i ? next++ : component[static_cast<std::size_t>(root)];
      const Run& x = runs[static_cast<std::size_t>(i)];
      std::fill(label.begin() + static_cast<long>(r) * len + x.begin,
                label.begin() + static_cast<long>(r) * len + x.end, component[static_cast<std::size_t>(i)]);
    }
  return label;
}

float interpolate_cost(const CMap& m, const CostField& field, const Config& q) {
  const int d = m.dims();
  std::vector<int> base(d);
  std::vector<double> frac(d);
  for (int j = 0; j < d; ++j) {
    const double u = std::clamp((q[j] - m.limits[j].min) / m.step(j) - 0.5, 0.0, m.n[j] - 1.0);
    base[j] = std::min(static_cast<int>(std::floor(u)), m.n[j] - 2);
    frac[j] = u - base[j];
  }
  double sum = 0, wsum = 0;
  std::vector<int> idx(d);
  for (int corner = 0; corner < (1 << d); ++corner) {
    double w = 1;
    for (int j = 0; j < d; ++j) {
      const int bit = (corner >> j) & 1;
      idx[j] = base[j] + bit;
      w *= bit ? frac[j] : 1 - frac[j];
    }
    const float c = field.cost[m.flat(idx)];
    if (!std::isfinite(c) || w <= 0) continue;
    sum += w * c;
    wsum += w;
  }
  return wsum > 0 ? static_cast<float>(sum / wsum) : kUnreachableCost;
}

}  // namespace c2g
