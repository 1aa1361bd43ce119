// Overhead depth images: 16-bit millimetre readings -> points in the workspace frame -> voxels on the robot's grid
// (the grid the OctoMap source uses: the robot's reach at the map resolution, aligned to multiples of it).
// docs/depth_camera.md draws the camera parameters and the rules below.
//
// Under a robot on a table (arm3) a camera above the table sees the tops of things, and the table is part of the
// robot model, so: a reading at most one voxel above the table plane (or below it) is the table and no obstacle,
// and a reading above that fills its voxel column from the table up to it (what lies under a surface seen from
// above is taken as solid). An overhead image with extrusion and a depth image of the same boxes thus give the
// same workspace. A robot without a table (planar) gets each reading's voxel, nothing more.
// Everywhere, a zero reading (no return) and a reading beyond max_range add nothing.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "c2g/common/image_codec.hpp"
#include "c2g/common/status.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "reach_grid.hpp"

namespace c2g {

namespace {

Eigen::Vector3d vec3(const Vec3& a) { return Eigen::Vector3d(a[0], a[1], a[2]); }

Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

void check_options(const SourceParams& opt, const std::string& name) {
  if (!(opt.fx > 0 && opt.fy > 0) || !std::isfinite(opt.fx) || !std::isfinite(opt.fy))
    throw InputError(name + ": a depth image needs focal lengths fx and fy > 0 (pixels)");
  if (!std::isfinite(opt.cx) || !std::isfinite(opt.cy))
    throw InputError(name + ": the principal point cx, cy must be finite (pixels)");
  if (!vec3(opt.cam_pos).allFinite() || !vec3(opt.cam_rpy).allFinite())
    throw InputError(name + ": the camera position and roll, pitch, yaw must be finite");
  if (!(opt.depth_resolution > 0) || !std::isfinite(opt.depth_resolution))
    throw InputError(name + ": the depth map resolution must be a positive number of metres");
  if (!(opt.max_range > 0) || !std::isfinite(opt.max_range))
    throw InputError(name + ": the maximum range must be a positive number of metres");
}

DecodedImage decode_depth(const std::vector<uint8_t>& bytes, const std::string& name) {
  if (bytes.empty()) throw InputError(name + ": empty depth image");
  if (bytes.size() > kMaxInputBytes) throw InputError(name + ": depth image file above the size limit");
  return decode_image(bytes, ImageDepth::kGray16, kMaxImageSide, name);
}

}  // namespace

Workspace workspace_from_depth(const std::vector<uint8_t>& bytes, const RobotModel& robot, const SourceParams& opt,
                               const std::string& name) {
  check_options(opt, name);
  const DecodedImage img = decode_depth(bytes, name);
  Workspace ws = reach_grid(robot, opt.depth_resolution, name);
  const double res = opt.depth_resolution;
  const bool on_table = robot.has_table();
  const double table_top = on_table ? robot.table_z() + res : 0;  // readings at or below this are the table
  // The lowest voxel layer above the table: the first whose centre lies above the plane.
  const int z_floor =
      on_table ? std::max(0, static_cast<int>(std::floor((robot.table_z() - ws.origin.z()) / res - 0.5)) + 1) : 0;
  std::vector<int> column_top(static_cast<std::size_t>(ws.size.x()) * ws.size.y(), -1);
  const Eigen::Matrix3d rot = rpy_matrix(vec3(opt.cam_rpy));
  std::size_t readings = 0;
  for (int v = 0; v < img.rows; ++v) {
    for (int u = 0; u < img.cols; ++u) {
      const uint16_t mm = img.gray16[static_cast<std::size_t>(v) * img.cols + u];
      const double z = mm / 1000.0;
      if (mm == 0 || z > opt.max_range) continue;
      ++readings;
      // Pixel centres; optical z forward, image x right, image y down (row 0 is the top of the picture).
      const Eigen::Vector3d p =
          rot * Eigen::Vector3d((u + 0.5 - opt.cx) * z / opt.fx, (v + 0.5 - opt.cy) * z / opt.fy, z) +
          vec3(opt.cam_pos);
      if (on_table && p.z() <= table_top) continue;
      const Eigen::Vector3d g = (p - ws.origin) / res;
      // Compared as doubles before any cast: extreme intrinsics put points far outside the grid (or at inf, NaN).
      if (!g.allFinite() || g.x() < 0 || g.y() < 0 || g.x() >= ws.size.x() || g.y() >= ws.size.y()) continue;
      const int x = static_cast<int>(g.x()), y = static_cast<int>(g.y());
      const double gz = std::floor(g.z());
      if (on_table) {
        // Taller than the grid: the whole column is blocked.
        int& top = column_top[static_cast<std::size_t>(y) * ws.size.x() + x];
        top = std::max(top, static_cast<int>(std::min<double>(gz, ws.size.z() - 1)));
      } else if (gz >= 0 && gz < ws.size.z()) {
        ws.occupied[ws.index(x, y, static_cast<int>(gz))] = 1;
      }
    }
  }
  if (readings == 0)
    throw InputError(name + ": no depth readings above zero and within the maximum range of " +
                     std::to_string(opt.max_range) + " m");
  for (int y = 0; y < ws.size.y(); ++y)
    for (int x = 0; x < ws.size.x(); ++x)
      for (int z = z_floor; z <= column_top[static_cast<std::size_t>(y) * ws.size.x() + x]; ++z)
        ws.occupied[ws.index(x, y, z)] = 1;
  return ws;
}

}  // namespace c2g
