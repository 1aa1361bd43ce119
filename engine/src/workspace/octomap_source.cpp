// OctoMap (.bt / .ot) files. The map is cropped to the robot's reach and expanded to its finest voxels, which keeps
// the geometry exact (a pruned leaf is the union of its children).
#include <octomap/octomap.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>

#include "c2g/common/status.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "reach_grid.hpp"

namespace c2g {

namespace {

// OctoMap reports progress on stdout (the tool prints JSON there) and every problem of a corrupt file on stderr (our
// InputError says it once, in a server's log too): both go to a sink while it reads. The streams are process-wide,
// so concurrent loads take turns; otherwise one load could restore the other's sink, freed by then.
class QuietOctomap {
 public:
  QuietOctomap() : lock_(mu()), out_(std::cout.rdbuf(sink_.rdbuf())), err_(std::cerr.rdbuf(sink_.rdbuf())) {}
  ~QuietOctomap() {
    std::cout.rdbuf(out_);
    std::cerr.rdbuf(err_);
  }

 private:
  static std::mutex& mu() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::ostringstream sink_;
  std::streambuf* out_;
  std::streambuf* err_;
};

std::unique_ptr<octomap::OcTree> parse_octree(const std::vector<uint8_t>& bytes, const std::string& name) {
  const std::string text(bytes.begin(), bytes.end());
  std::istringstream in(text);
  QuietOctomap quiet;
  if (text.rfind("# Octomap OcTree binary file", 0) == 0) {
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(in)) throw InputError(name + ": corrupt or truncated OctoMap binary (.bt) file");
    return tree;
  }
  if (text.rfind("# Octomap OcTree file", 0) == 0) {
    std::unique_ptr<octomap::AbstractOcTree> abstract(octomap::AbstractOcTree::read(in));
    if (!abstract) throw InputError(name + ": corrupt or truncated OctoMap (.ot) file");
    auto* tree = dynamic_cast<octomap::OcTree*>(abstract.get());
    if (!tree) throw InputError(name + ": the .ot file holds a " + abstract->getTreeType() + ", not an OcTree");
    abstract.release();
    return std::unique_ptr<octomap::OcTree>(tree);
  }
  throw InputError(name + ": not an OctoMap file (no '# Octomap OcTree' header)");
}

Workspace workspace_from_octree(const octomap::OcTree& tree, const RobotModel& robot, const std::string& name) {
  const double res = tree.getResolution();
  if (!(res > 0) || !std::isfinite(res)) throw InputError(name + ": OctoMap resolution is not positive");
  Workspace ws = reach_grid(robot, res, name);
  const Eigen::Vector3d top = ws.origin + ws.size.cast<double>().cwiseProduct(ws.voxel);
  // OctoMap holds nodes only within its 16-bit keys (+-32768 voxels about 0). Its box iterator given a corner past
  // them dereferences a null tree (fuzzing: a base at x = 4000 m under a 0.1 m map), so the box is cut to the keys'
  // range first; past it the map has no nodes, which reads as free, as unmapped space does everywhere.
  const double key_lo = -32768.0 * res + res / 2, key_hi = 32767.0 * res - res / 2;  // extreme voxels' centres
  octomap::point3d bmin, bmax;
  for (int a = 0; a < 3; ++a) {
    const double from = std::max(ws.origin[a], key_lo), to = std::min(top[a], key_hi);
    if (!(from <= to)) return ws;  // the reach lies wholly past the map's keys
    bmin(a) = static_cast<float>(from);
    bmax(a) = static_cast<float>(to);
  }
  for (auto it = tree.begin_leafs_bbx(bmin, bmax), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double half = it.getSize() / 2;
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    int from[3], to[3];
    for (int a = 0; a < 3; ++a) {
      from[a] = std::max(0, static_cast<int>(std::lround((c[a] - half - ws.origin[a]) / res)));
      to[a] = std::min(ws.size[a], static_cast<int>(std::lround((c[a] + half - ws.origin[a]) / res)));
    }
    for (int z = from[2]; z < to[2]; ++z)
      for (int y = from[1]; y < to[1]; ++y)
        for (int x = from[0]; x < to[0]; ++x) ws.occupied[ws.index(x, y, z)] = 1;
  }
  return ws;
}

}  // namespace

Workspace workspace_from_octomap(const std::vector<uint8_t>& bytes, const RobotModel& robot, const std::string& name) {
  if (bytes.empty()) throw InputError(name + ": empty OctoMap file");
  const auto tree = parse_octree(bytes, name);
  if (tree->size() == 0) throw InputError(name + ": the OctoMap has no nodes");
  return workspace_from_octree(*tree, robot, name);
}

}  // namespace c2g
