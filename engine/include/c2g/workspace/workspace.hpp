#pragma once
// A workspace is a regular grid of axis-aligned voxels in metres; each occupied voxel is a solid box.
// Voxels may be anisotropic: an overhead image under arm3 is one layer of height `extrude`.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace c2g {

struct Workspace {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // min corner of voxel (0,0,0)
  Eigen::Vector3d voxel = Eigen::Vector3d::Ones();   // voxel edge lengths
  Eigen::Vector3i size = Eigen::Vector3i::Zero();    // voxels per axis
  std::vector<uint8_t> occupied;                     // x fastest, then y, then z
  std::string description;                           // where it came from, for messages

  std::size_t index(int x, int y, int z) const {
    return static_cast<std::size_t>(x) +
           static_cast<std::size_t>(size.x()) * (y + static_cast<std::size_t>(size.y()) * z);
  }
  bool occ(int x, int y, int z) const { return occupied[index(x, y, z)] != 0; }
  void box(int x, int y, int z, Eigen::Vector3d* lo, Eigen::Vector3d* hi) const;
  std::size_t occupied_count() const;
  // Calls f(x, y, z) for every occupied voxel, x fastest.
  template <typename F>
  void for_each_occupied(F&& f) const {
    for (int z = 0; z < size.z(); ++z)
      for (int y = 0; y < size.y(); ++y)
        for (int x = 0; x < size.x(); ++x)
          if (occ(x, y, z)) f(x, y, z);
  }
  // Bytes of a content hash input: geometry and occupancy (used for cache keys).
  std::string fingerprint() const;
};

// The largest workspace grid we accept (voxels). Bigger inputs are refused with a message, not clamped.
constexpr std::size_t kMaxWorkspaceVoxels = 64u * 1024u * 1024u;

}  // namespace c2g
