#include "c2g/cmap/cmap.hpp"

#include <algorithm>
#include <cmath>

namespace c2g {

Config CMap::center(std::size_t flat_index) const {
  const auto idx = unflat(flat_index);
  Config q(dims());
  for (int j = 0; j < dims(); ++j) q[j] = limits[j].min + (idx[j] + 0.5) * step(j);
  return q;
}

std::size_t CMap::flat(const std::vector<int>& idx) const {
  std::size_t f = 0;
  for (int j = 0; j < dims(); ++j) f = f * static_cast<std::size_t>(n[j]) + static_cast<std::size_t>(idx[j]);
  return f;
}

std::vector<int> CMap::unflat(std::size_t f) const {
  std::vector<int> idx(n.size());
  for (int j = dims() - 1; j >= 0; --j) {
    idx[j] = static_cast<int>(f % static_cast<std::size_t>(n[j]));
    f /= static_cast<std::size_t>(n[j]);
  }
  return idx;
}

std::vector<int> CMap::cell_of(const Config& q) const {
  std::vector<int> idx(n.size());
  for (int j = 0; j < dims(); ++j) idx[j] = index_of(j, q[j]);
  return idx;
}

int CMap::index_of(int j, double x) const {
  return std::clamp(static_cast<int>(std::floor((x - limits[j].min) / step(j))), 0, n[j] - 1);
}

bool CMap::crosses_free_cells(const Config& a, const Config& b) const {
  double cells_spanned = 0;
  for (int j = 0; j < dims(); ++j) cells_spanned = std::max(cells_spanned, std::abs(b[j] - a[j]) / step(j));
  const int samples = static_cast<int>(std::ceil(4 * cells_spanned)) + 1;
  for (int s = 0; s <= samples; ++s) {
    const double t = static_cast<double>(s) / samples;
    std::size_t f = 0;
    for (int j = 0; j < dims(); ++j)
      f = f * static_cast<std::size_t>(n[j]) + static_cast<std::size_t>(index_of(j, a[j] + t * (b[j] - a[j])));
    if (cells[f]) return false;
  }
  return true;
}

double CMap::free_fraction() const {
  if (cells.empty()) return 0;
  return static_cast<double>(std::count(cells.begin(), cells.end(), 0)) / static_cast<double>(cells.size());
}

CMap empty_cmap(const RobotModel& robot) {
  CMap m;
  m.n = robot.cmap_cells();
  m.limits = robot.limits();
  std::size_t total = 1;
  for (int c : m.n) total *= static_cast<std::size_t>(c);
  m.cells.assign(total, 0);
  return m;
}

}  // namespace c2g
