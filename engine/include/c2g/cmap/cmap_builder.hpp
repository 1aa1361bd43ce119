#pragma once
// Two C-map builders that must agree: the reference (FCL at every cell centre) and the fast table sweep.
#include <memory>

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
  CMap build(const Workspace& ws) const;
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

// Builds (and caches per robot + grid geometry, process-wide and on disk: cmap_table_cache.hpp) the table, then
// sweeps. Thread-safe.
CMap build_cmap_fast(const RobotModel& robot, const Workspace& ws);

// Exact capsule vs axis-aligned box overlap (distance from segment to box <= radius).
bool capsule_overlaps_box(const Capsule& c, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

}  // namespace c2g
