// Overhead images: pixel (r, c) is the square centred at x = (c + 0.5) mpp, y = (rows - r - 0.5) mpp.
// Messages name the fields (metres per pixel, extrusion height), not CLI flags: DDS clients receive them too.
#include <cmath>

#include "c2g/common/image_codec.hpp"
#include "c2g/common/status.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g {

Workspace workspace_from_gray(const std::vector<uint8_t>& gray, int rows, int cols, const RobotModel& robot,
                              const SourceParams& opt, const std::string& name) {
  if (!(opt.mpp > 0) || !std::isfinite(opt.mpp))
    throw InputError(name + ": metres per pixel must be a positive number");
  if (opt.threshold < 1 || opt.threshold > 255) throw InputError(name + ": grey threshold must be in [1, 255]");
  if (rows <= 0 || cols <= 0) throw InputError(name + ": image has no pixels");
  if (rows > kMaxImageSide || cols > kMaxImageSide)
    throw InputError(name + ": image is " + std::to_string(cols) + "x" + std::to_string(rows) +
                     " pixels, above the limit of " + std::to_string(kMaxImageSide) + " per side");
  Workspace ws;
  ws.description = name;
  ws.size = Eigen::Vector3i(cols, rows, 1);
  if (robot.has_table()) {
    if (!(opt.extrude > 0) || !std::isfinite(opt.extrude))
      throw InputError(name + ": an overhead image under a robot on a table (" + robot.kind() +
                       ") needs an extrusion height > 0 (obstacle height above the table, metres)");
    ws.origin = Eigen::Vector3d(0, 0, robot.table_z());
    ws.voxel = Eigen::Vector3d(opt.mpp, opt.mpp, opt.extrude);
  } else {
    // The planar arm moves in z = 0; obstacles are slabs through that plane.
    ws.origin = Eigen::Vector3d(0, 0, -0.5);
    ws.voxel = Eigen::Vector3d(opt.mpp, opt.mpp, 1.0);
  }
  ws.occupied.assign(static_cast<std::size_t>(rows) * cols, 0);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      if (gray[static_cast<std::size_t>(r) * cols + c] < opt.threshold) ws.occupied[ws.index(c, rows - 1 - r, 0)] = 1;
  return ws;
}

Workspace workspace_from_image(const std::vector<uint8_t>& bytes, const RobotModel& robot, const SourceParams& opt,
                               const std::string& name) {
  if (bytes.empty()) throw InputError(name + ": empty image");
  if (bytes.size() > kMaxInputBytes) throw InputError(name + ": image file above the size limit");
  const DecodedImage img = decode_image(bytes, ImageDepth::kGray8, kMaxImageSide, name);
  return workspace_from_gray(img.gray8, img.rows, img.cols, robot, opt, name);
}

}  // namespace c2g
