#include "c2g/cmap/cmap_builder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "c2g/cmap/cmap_table_cache.hpp"
#include "c2g/cmap/segment_box.hpp"
#include "c2g/common/status.hpp"
#include "c2g/common/timer.hpp"

namespace c2g {

CMap build_cmap_reference(const RobotModel& robot, const CollisionChecker& checker) {
  CMap m = empty_cmap(robot);
  for (std::size_t i = 0; i < m.total(); ++i) m.cells[i] = checker.in_collision(m.center(i)) ? 1 : 0;
  return m;
}

namespace {

double point_segment_dist2(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& d) {
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + t * d - p).squaredNorm();
}

// Voxels of `ws` geometry that the capsule overlaps, found block by block (blocks of up to 4^3 voxels are accepted
// or rejected whole when they lie entirely inside or outside the capsule).
void rasterize_capsule(const Capsule& c, const Eigen::Vector3d& origin, const Eigen::Vector3d& voxel,
                       const Eigen::Vector3i& size, std::vector<uint32_t>* out) {
  const Eigen::Vector3d d = c.b - c.a;
  const double r2 = c.radius * c.radius;
  const Eigen::Vector3d lo = c.a.cwiseMin(c.b).array() - c.radius, hi = c.a.cwiseMax(c.b).array() + c.radius;
  int from[3], to[3], block[3];
  for (int k = 0; k < 3; ++k) {
    // Clamped to the grid as doubles before the cast: with voxels of 1e-300 m (a request's mpp may be any positive
    // number) the quotients overflow int.
    const double n = size[k];
    from[k] = static_cast<int>(std::clamp(std::floor((lo[k] - origin[k]) / voxel[k]), 0.0, n));
    to[k] = static_cast<int>(std::clamp(std::floor((hi[k] - origin[k]) / voxel[k]) + 1, 0.0, n));
    if (from[k] >= to[k]) return;
    block[k] = std::min(4, to[k] - from[k]);
  }
  auto voxel_box = [&](int x0, int y0, int z0, int x1, int y1, int z1, Eigen::Vector3d* blo, Eigen::Vector3d* bhi) {
    *blo = origin + Eigen::Vector3d(x0 * voxel.x(), y0 * voxel.y(), z0 * voxel.z());
    *bhi = origin + Eigen::Vector3d(x1 * voxel.x(), y1 * voxel.y(), z1 * voxel.z());
  };
  auto emit = [&](int x, int y, int z) {
    out->push_back(
        static_cast<uint32_t>(x + static_cast<std::size_t>(size.x()) * (y + static_cast<std::size_t>(size.y()) * z)));
  };
  for (int bz = from[2]; bz < to[2]; bz += block[2]) {
    for (int by = from[1]; by < to[1]; by += block[1]) {
      for (int bx = from[0]; bx < to[0]; bx += block[0]) {
        const int ex = std::min(bx + block[0], to[0]), ey = std::min(by + block[1], to[1]),
                  ez = std::min(bz + block[2], to[2]);
        Eigen::Vector3d blo, bhi;
        voxel_box(bx, by, bz, ex, ey, ez, &blo, &bhi);
        if (segment_box_distance2(c.a, c.b, blo, bhi) > r2) continue;
        bool inside = true;  // the capsule is convex: the block is inside when all its corners are
        for (int corner = 0; corner < 8 && inside; ++corner) {
          const Eigen::Vector3d p((corner & 1) ? bhi.x() : blo.x(), (corner & 2) ? bhi.y() : blo.y(),
                                  (corner & 4) ? bhi.z() : blo.z());
          inside = point_segment_dist2(p, c.a, d) <= r2;
        }
        for (int z = bz; z < ez; ++z)
          for (int y = by; y < ey; ++y)
            for (int x = bx; x < ex; ++x) {
              if (!inside) {
                Eigen::Vector3d vlo, vhi;
                voxel_box(x, y, z, x + 1, y + 1, z + 1, &vlo, &vhi);
                if (segment_box_distance2(c.a, c.b, vlo, vhi) > r2) continue;
              }
              emit(x, y, z);
            }
      }
    }
  }
}

}  // namespace

bool capsule_overlaps_box(const Capsule& c, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return segment_box_distance2(c.a, c.b, lo, hi) <= c.radius * c.radius;
}

CMapTable::CMapTable(const RobotModel& robot, const Workspace& grid)
    : n_(robot.cmap_cells()), limits_(robot.limits()), origin_(grid.origin), voxel_(grid.voxel), size_(grid.size) {
  Timer timer;
  const CMap shape = empty_cmap(robot);
  const std::size_t voxels = static_cast<std::size_t>(size_.x()) * size_.y() * size_.z();
  const auto prefixes = robot.body_joint_prefix();
  for (std::size_t b = 0; b < prefixes.size(); ++b) {
    BodyTable table;
    table.prefix = prefixes[b];
    std::size_t count = 1;
    for (int j = 0; j < table.prefix; ++j) count *= static_cast<std::size_t>(n_[j]);
    // Per prefix cell, the voxels its body covers; then transpose to voxel -> prefix cells.
    std::vector<uint32_t> vox, owner;
    std::vector<uint32_t> scratch;
    for (std::size_t p = 0; p < count; ++p) {
      Config q(robot.dof());
      std::size_t rest = p;
      for (int j = robot.dof() - 1; j >= 0; --j) {
        if (j >= table.prefix) {
          q[j] = (limits_[j].min + limits_[j].max) / 2;  // the body does not depend on this joint
          continue;
        }
        const int i = static_cast<int>(rest % static_cast<std::size_t>(n_[j]));
        rest /= static_cast<std::size_t>(n_[j]);
        q[j] = limits_[j].min + (i + 0.5) * shape.step(j);
      }
      scratch.clear();
      rasterize_capsule(robot.bodies(q)[b], origin_, voxel_, size_, &scratch);
      for (uint32_t v : scratch) {
        vox.push_back(v);
        owner.push_back(static_cast<uint32_t>(p));
      }
    }
    table.offsets.assign(voxels + 1, 0);
    for (uint32_t v : vox) ++table.offsets[v + 1];
    for (std::size_t v = 0; v < voxels; ++v) table.offsets[v + 1] += table.offsets[v];
    table.cells.resize(vox.size());
    std::vector<uint32_t> fill(table.offsets.begin(), table.offsets.end() - 1);
    for (std::size_t i = 0; i < vox.size(); ++i) table.cells[fill[vox[i]]++] = owner[i];
    bodies_.push_back(std::move(table));
  }
  static_mask_.resize(shape.total());
  for (std::size_t i = 0; i < shape.total(); ++i) static_mask_[i] = robot.self_or_table_collision(shape.center(i));
  build_ms_ = timer.ms();
}

bool CMapTable::matches(const Workspace& ws) const {
  return ws.origin == origin_ && ws.voxel == voxel_ && ws.size == size_;
}

std::size_t CMapTable::memory_bytes() const {
  std::size_t bytes = static_mask_.size();
  for (const auto& b : bodies_) bytes += (b.offsets.size() + b.cells.size()) * sizeof(uint32_t);
  return bytes;
}

CMap CMapTable::build(const Workspace& ws, const StopCheck& stop) const {
  CMap m;
  m.n = n_;
  m.limits = limits_;
  m.cells = static_mask_;
  std::vector<std::vector<uint8_t>> blocked(bodies_.size());
  std::vector<std::size_t> stride(bodies_.size());
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    std::size_t count = 1, s = 1;
    for (int j = 0; j < static_cast<int>(n_.size()); ++j)
      (j < bodies_[b].prefix ? count : s) *= static_cast<std::size_t>(n_[j]);
    blocked[b].assign(count, 0);
    stride[b] = s;
  }
  const std::size_t voxels = ws.occupied.size();
  for (std::size_t v = 0; v < voxels; ++v) {
    if ((v & 4095) == 0 && stop && stop()) return CMap();
    if (!ws.occupied[v]) continue;
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      const auto& t = bodies_[b];
      for (uint32_t i = t.offsets[v]; i < t.offsets[v + 1]; ++i) blocked[b][t.cells[i]] = 1;
    }
  }
  for (std::size_t f = 0; f < m.cells.size(); ++f) {
    if (m.cells[f]) continue;
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
      if (blocked[b][f / stride[b]]) {
        m.cells[f] = 1;
        break;
      }
    }
  }
  return m;
}

std::string cmap_table_key(const RobotModel& robot, const Workspace& grid) {
  std::ostringstream key;
  key.precision(17);
  key << robot.definition() << " | grid " << grid.origin.transpose() << ' ' << grid.voxel.transpose() << ' '
      << grid.size.transpose();
  return key.str();
}

CMapTables::CMapTables(std::size_t max_bytes, std::size_t max_tables)
    : max_bytes_(max_bytes), max_tables_(max_tables) {}

std::shared_ptr<const CMapTable> CMapTables::table(const RobotModel& robot, const Workspace& grid) {
  const std::string key = cmap_table_key(robot, grid);
  {
    std::lock_guard<std::mutex> lock(mu_);
    for (auto it = tables_.begin(); it != tables_.end(); ++it) {
      if (it->first == key) {
        tables_.splice(tables_.begin(), tables_, it);
        return it->second;
      }
    }
  }
  // Built outside the lock (seconds for big grids); two threads may both build a new key, one copy is kept.
  std::shared_ptr<const CMapTable> table = load_cached_table(key);  // another process may have built it
  if (!table) {
    table = std::make_shared<const CMapTable>(robot, grid);
    store_cached_table(key, *table);
  }
  std::lock_guard<std::mutex> lock(mu_);
  for (const auto& [k, t] : tables_)
    if (k == key) return t;
  tables_.emplace_front(key, table);
  bytes_ += table->memory_bytes();
  trim_locked();
  return table;
}

void CMapTables::trim_locked() {
  while (!tables_.empty() && (tables_.size() > max_tables_ || bytes_ > max_bytes_)) {
    bytes_ -= tables_.back().second->memory_bytes();
    tables_.pop_back();
  }
}

std::size_t CMapTables::memory_bytes() const {
  std::lock_guard<std::mutex> lock(mu_);
  return bytes_;
}

std::size_t CMapTables::size() const {
  std::lock_guard<std::mutex> lock(mu_);
  return tables_.size();
}

CMap build_cmap_fast(const RobotModel& robot, const Workspace& ws, CMapTables* tables, const StopCheck& stop) {
  if (tables) return tables->table(robot, ws)->build(ws, stop);
  CMapTables once(std::size_t(1) << 62, 1);
  return once.table(robot, ws)->build(ws, stop);
}

}  // namespace c2g
