// OctoMap (.bt / .ot) and depth images (via an OctoMap). The map is cropped to the robot's reach and expanded to
// its finest voxels, which keeps the geometry exact (a pruned leaf is the union of its children).
#include <octomap/octomap.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iostream>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "c2g/common/status.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g {

namespace {

// OctoMap reports progress on stdout; keep it off stdout (the tool prints JSON there).
class QuietStdout {
 public:
  QuietStdout() : old_(std::cout.rdbuf(sink_.rdbuf())) {}
  ~QuietStdout() { std::cout.rdbuf(old_); }

 private:
  std::ostringstream sink_;
  std::streambuf* old_;
};

std::unique_ptr<octomap::OcTree> parse_octree(const std::vector<uint8_t>& bytes, const std::string& name) {
  const std::string text(bytes.begin(), bytes.end());
  std::istringstream in(text);
  QuietStdout quiet;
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
  Eigen::Vector3d lo, hi;
  robot.reach_box(&lo, &hi);
  Workspace ws;
  ws.description = name;
  ws.voxel = Eigen::Vector3d::Constant(res);
  // Align the crop to OctoMap's voxel boundaries (multiples of the resolution), so voxels map one to one.
  for (int a = 0; a < 3; ++a) {
    ws.origin[a] = std::floor(lo[a] / res) * res;
    const double n = std::ceil((hi[a] - ws.origin[a]) / res);
    if (n * n > static_cast<double>(kMaxWorkspaceVoxels))
      throw InputError(name + ": resolution " + std::to_string(res) + " m is too fine for the robot's reach");
    ws.size[a] = static_cast<int>(n);
  }
  const double total = static_cast<double>(ws.size.x()) * ws.size.y() * ws.size.z();
  if (total > static_cast<double>(kMaxWorkspaceVoxels))
    throw InputError(name + ": the robot's reach covers " + std::to_string(static_cast<long>(total)) +
                     " voxels at resolution " + std::to_string(res) + " m, above the limit of " +
                     std::to_string(kMaxWorkspaceVoxels));
  ws.occupied.assign(static_cast<std::size_t>(total), 0);
  const Eigen::Vector3d top = ws.origin + ws.size.cast<double>().cwiseProduct(ws.voxel);
  const octomap::point3d bmin(static_cast<float>(ws.origin.x()), static_cast<float>(ws.origin.y()),
                              static_cast<float>(ws.origin.z()));
  const octomap::point3d bmax(static_cast<float>(top.x()), static_cast<float>(top.y()), static_cast<float>(top.z()));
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

Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

Workspace workspace_from_octomap(const std::vector<uint8_t>& bytes, const RobotModel& robot, const std::string& name) {
  if (bytes.empty()) throw InputError(name + ": empty OctoMap file");
  const auto tree = parse_octree(bytes, name);
  if (tree->size() == 0) throw InputError(name + ": the OctoMap has no nodes");
  return workspace_from_octree(*tree, robot, name);
}

Workspace workspace_from_depth(const std::vector<uint8_t>& bytes, const RobotModel& robot, const DepthOptions& opt,
                               const std::string& name) {
  if (bytes.empty()) throw InputError(name + ": empty depth image");
  if (!(opt.fx > 0 && opt.fy > 0)) throw InputError(name + ": depth images need intrinsics --fx and --fy > 0");
  if (!(opt.resolution > 0)) throw InputError(name + ": depth map resolution must be positive");
  cv::Mat img;
  try {
    img = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<uint8_t*>(bytes.data())),
                       cv::IMREAD_UNCHANGED | cv::IMREAD_ANYDEPTH);
  } catch (const cv::Exception& e) {
    throw InputError(name + ": cannot decode depth image: " + e.what());
  }
  if (img.empty()) throw InputError(name + ": not an image OpenCV can decode (corrupt or unknown format)");
  if (img.type() != CV_16UC1) throw InputError(name + ": a depth image must be 16-bit single-channel millimetres");
  if (img.rows > kMaxImageSide || img.cols > kMaxImageSide) throw InputError(name + ": depth image too large");
  const Eigen::Matrix3d rot = rpy_matrix(opt.cam_rpy);
  octomap::OcTree tree(opt.resolution);
  for (int v = 0; v < img.rows; ++v) {
    for (int u = 0; u < img.cols; ++u) {
      const double z = img.at<uint16_t>(v, u) / 1000.0;
      if (z <= 0 || z > opt.max_range) continue;
      const Eigen::Vector3d p_cam((u + 0.5 - opt.cx) * z / opt.fx, (v + 0.5 - opt.cy) * z / opt.fy, z);
      const Eigen::Vector3d p = rot * p_cam + opt.cam_pos;
      tree.updateNode(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())),
                      true);
    }
  }
  if (tree.size() == 0) throw InputError(name + ": no valid depth readings within range");
  return workspace_from_octree(tree, robot, name);
}

}  // namespace c2g
