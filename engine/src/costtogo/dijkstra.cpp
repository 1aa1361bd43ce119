#include "c2g/costtogo/dijkstra.hpp"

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

std::vector<int> connected_components(const CMap& m, const StopCheck& stop) {
  std::vector<int> label(m.total(), -1);
  const GridNeighbours neighbours(m);
  int next = 0;
  std::vector<std::size_t> stack;
  for (std::size_t s = 0; s < m.total(); ++s) {
    if ((s & 1023) == 0 && stop && stop()) return {};
    if (m.blocked(s) || label[s] >= 0) continue;
    label[s] = next;
    stack.push_back(s);
    for (std::size_t popped = 1; !stack.empty(); ++popped) {
      if ((popped & 1023) == 0 && stop && stop()) return {};
      const std::size_t u = stack.back();
      stack.pop_back();
      neighbours.for_each(u, [&](std::size_t v, float) {
        if (m.blocked(v) || label[v] >= 0) return;
        label[v] = next;
        stack.push_back(v);
      });
    }
    ++next;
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
