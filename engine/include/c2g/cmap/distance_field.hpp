#pragma once
// Exact Euclidean distances of a workspace grid (docs/design.md, "Certified checks"): for every voxel centre, the
// distance to the nearest occupied box and, for occupied voxels, the distance to the nearest free point (free voxels
// and everything outside the grid). Distances are to the boxes themselves, not to their centres, so the bounds below
// lose nothing to voxel size beyond the offset of a query point from its voxel's centre. Both fields are 1-Lipschitz.
#include <Eigen/Core>
#include <atomic>
#include <mutex>
#include <vector>

#include "c2g/workspace/workspace.hpp"

namespace c2g {

class DistanceField {
 public:
  explicit DistanceField(const Workspace& ws);

  // Lower bound of the distance (metres) from x to the nearest occupied box; 0 where x may be inside one.
  double clearance(const Eigen::Vector3d& x) const;
  // Upper bound of the signed distance at x (negative inside the boxes: minus the depth); +infinity outside the grid,
  // where nothing can be proven occupied. The depth field is built on the first call (only proofs need it).
  double signed_upper(const Eigen::Vector3d& x) const;
  // Spacing (metres) at which a segment is sampled for clearance(): the smallest voxel edge of the axes the grid varies
  // along.
  double spacing() const { return spacing_; }
  bool has_obstacles() const { return has_obstacles_; }
  // Bytes held, the depth field included once it is built (safe while another thread builds it).
  std::size_t memory_bytes() const {
    return outside_.capacity() * sizeof(float) + inside_bytes_.load(std::memory_order_acquire) +
           grid_.occupied.capacity();
  }

 private:
  std::size_t voxel_of(const Eigen::Vector3d& p, Eigen::Vector3d* centre) const;
  Eigen::Vector3d origin_, voxel_, hi_, inv_voxel_;
  Eigen::Vector3i size_;
  std::vector<float> outside_;  // distance from the centre to the nearest occupied box (0 for occupied voxels)
  void build_inside() const;
  Workspace grid_;  // geometry and occupancy, kept for the lazily built depth field
  mutable std::once_flag inside_once_;
  mutable std::vector<float> inside_;  // distance from the centre to the nearest free point (0 for free voxels)
  mutable std::atomic<std::size_t> inside_bytes_{0};  // set when inside_ is complete
  double spacing_ = 0;
  double slack_ = 0;  // metres: rounding of double coordinates at the grid's distance from the origin
  bool has_obstacles_ = false;
};

}  // namespace c2g
