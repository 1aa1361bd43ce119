#include "c2g/costtogo/dijkstra.hpp"

#include <cmath>
#include <queue>

namespace c2g {

std::vector<std::vector<int>> neighbour_offsets(int dims) {
  std::vector<std::vector<int>> out;
  int total = 1;
  for (int d = 0; d < dims; ++d) total *= 3;
  for (int code = 0; code < total; ++code) {
    std::vector<int> o(dims);
    int c = code;
    bool zero = true;
    for (int d = 0; d < dims; ++d) {
      o[d] = c % 3 - 1;
      c /= 3;
      zero = zero && o[d] == 0;
    }
    if (!zero) out.push_back(o);
  }
  return out;
}

namespace {

// Neighbour steps of a grid as flat-index deltas with their lengths and per-axis moves (for bounds checks).
struct Stencil {
  std::vector<long> delta;
  std::vector<float> cost;
  std::vector<std::vector<int>> move;
};

Stencil make_stencil(const CMap& m) {
  Stencil s;
  for (const auto& o : neighbour_offsets(m.dims())) {
    long delta = 0;
    double len2 = 0;
    for (int j = 0; j < m.dims(); ++j) {
      delta = delta * m.n[j] + o[j];
      len2 += (o[j] * m.step(j)) * (o[j] * m.step(j));
    }
    s.delta.push_back(delta);
    s.cost.push_back(static_cast<float>(std::sqrt(len2)));
    s.move.push_back(o);
  }
  return s;
}

// Grid coordinates of a flat index without allocating (dims <= 3).
struct Coord {
  int v[3];
};
Coord coord_of(const CMap& m, std::size_t f) {
  Coord c{};
  for (int j = m.dims() - 1; j >= 0; --j) {
    c.v[j] = static_cast<int>(f % static_cast<std::size_t>(m.n[j]));
    f /= static_cast<std::size_t>(m.n[j]);
  }
  return c;
}

bool inside(const CMap& m, const Coord& c, const std::vector<int>& move) {
  for (int j = 0; j < m.dims(); ++j) {
    const int v = c.v[j] + move[j];
    if (v < 0 || v >= m.n[j]) return false;
  }
  return true;
}

}  // namespace

CostField dijkstra(const CMap& m, std::size_t goal) { return dijkstra_weighted(m, goal, nullptr); }

CostField dijkstra_weighted(const CMap& m, std::size_t goal, const std::vector<float>* weight) {
  CostField field;
  field.n = m.n;
  field.cost.assign(m.total(), kUnreachableCost);
  if (goal >= m.total() || m.blocked(goal)) return field;
  const Stencil st = make_stencil(m);
  using Item = std::pair<float, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  field.cost[goal] = 0;
  open.push({0.0f, goal});
  while (!open.empty()) {
    const auto [c, u] = open.top();
    open.pop();
    if (c > field.cost[u]) continue;
    const Coord idx = coord_of(m, u);
    for (std::size_t k = 0; k < st.delta.size(); ++k) {
      if (!inside(m, idx, st.move[k])) continue;
      const std::size_t v = static_cast<std::size_t>(static_cast<long>(u) + st.delta[k]);
      if (m.blocked(v)) continue;
      const float nc = c + st.cost[k] * (weight ? 0.5f * ((*weight)[u] + (*weight)[v]) : 1.0f);
      if (nc < field.cost[v]) {
        field.cost[v] = nc;
        open.push({nc, v});
      }
    }
  }
  return field;
}

std::vector<int> connected_components(const CMap& m) {
  std::vector<int> label(m.total(), -1);
  const Stencil st = make_stencil(m);
  int next = 0;
  std::vector<std::size_t> stack;
  for (std::size_t s = 0; s < m.total(); ++s) {
    if (m.blocked(s) || label[s] >= 0) continue;
    label[s] = next;
    stack.push_back(s);
    while (!stack.empty()) {
      const std::size_t u = stack.back();
      stack.pop_back();
      const Coord idx = coord_of(m, u);
      for (std::size_t k = 0; k < st.delta.size(); ++k) {
        if (!inside(m, idx, st.move[k])) continue;
        const std::size_t v = static_cast<std::size_t>(static_cast<long>(u) + st.delta[k]);
        if (m.blocked(v) || label[v] >= 0) continue;
        label[v] = next;
        stack.push_back(v);
      }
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
