#pragma once
// Two C-map builders that must agree: the reference (FCL at every cell centre) and the fast table sweep.
#include <cstddef>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "c2g/cmap/cmap.hpp"
#include "c2g/cmap/collision_checker.hpp"
#include "c2g/workspace/workspace.hpp"

namespace c2g {

class CMapTableFile;  // cmap_table_cache.hpp: the disk cache reads and writes tables

// Reference: one exact collision query per cell centre.
CMap build_cmap_reference(const RobotModel& robot, const CollisionChecker& checker);

// Fast: for each body, a table from workspace voxel to the C-map cells (over the joints that body depends on)
// whose body overlaps that voxel. Building a C-map is then a sweep over the occupied voxels.
// The table depends on the robot and on the grid geometry (origin, voxel, size), not on occupancy.
class CMapTable {
 public:
  CMapTable(const RobotModel& robot, const Workspace& grid_geometry);
  // True when `ws` has the grid geometry this table was built for.
  bool matches(const Workspace& ws) const;
  // The C-map of a workspace on this table's grid; empty cells (n empty) when `stop` fired.
  CMap build(const Workspace& ws, const StopCheck& stop = {}) const;
  std::size_t memory_bytes() const;
  double build_ms() const { return build_ms_; }

 private:
  friend class CMapTableFile;
  CMapTable() = default;
  struct BodyTable {
    int prefix;                     // joints the body depends on
    std::vector<uint32_t> offsets;  // per voxel, into `cells` (size voxels + 1)
    std::vector<uint32_t> cells;    // prefix-cell indices
  };
  std::vector<BodyTable> bodies_;
  std::vector<uint8_t> static_mask_;  // table plane / self-collision per C-map cell
  std::vector<int> n_;
  std::vector<JointLimit> limits_;
  Eigen::Vector3d origin_, voxel_;
  Eigen::Vector3i size_;
  double build_ms_ = 0;
};

// The key of a table: the robot's definition (RobotModel::definition(), base included) and the grid geometry.
std::string cmap_table_key(const RobotModel& robot, const Workspace& grid);

// The fast builder's tables kept in memory by key, the most recently used first, at most `max_tables` of them and
// `max_bytes` in all (a table larger than that is used once and not kept); a table not in memory is read from the
// disk cache (cmap_table_cache.hpp) or built and written there. An explicit object owned by whoever builds C-maps
// (the service counts its bytes in its cache bound; the tool, training and the Python module hold one each).
// Thread-safe.
class CMapTables {
 public:
  explicit CMapTables(std::size_t max_bytes = std::size_t(1) << 30, std::size_t max_tables = 4);
  std::shared_ptr<const CMapTable> table(const RobotModel& robot, const Workspace& grid);
  std::size_t memory_bytes() const;
  std::size_t size() const;

 private:
  void trim_locked();
  const std::size_t max_bytes_, max_tables_;
  mutable std::mutex mu_;
  std::list<std::pair<std::string, std::shared_ptr<const CMapTable>>> tables_;  // most recent first
  std::size_t bytes_ = 0;
};

// The table of `ws`'s robot and grid geometry (from `tables`, or, without, from the disk cache or built for this
// call), then the sweep.
CMap build_cmap_fast(const RobotModel& robot, const Workspace& ws, CMapTables* tables = nullptr,
                     const StopCheck& stop = {});

// Exact capsule vs axis-aligned box overlap (distance from segment to box <= radius).
bool capsule_overlaps_box(const Capsule& c, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

}  // namespace c2g
