#include "reach_grid.hpp"

#include <cmath>

#include "c2g/common/status.hpp"
#include "c2g/common/types.hpp"

namespace c2g {

Workspace reach_grid(const RobotModel& robot, double res, const std::string& name) {
  Eigen::Vector3d lo, hi;
  robot.reach_box(&lo, &hi);
  // A coarser map would put the aligned crop's corners past what a float holds (OctoMap's bounding box is in floats:
  // a 7.7e70 m resolution made them -inf, a float-to-int cast in OctoMap; fuzzing).
  if (!(res <= kMaxCoordinate))
    throw InputError(name + ": resolution " + std::to_string(res) + " m is above the limit of " +
                     std::to_string(static_cast<long>(kMaxCoordinate)) + " m");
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
  return ws;
}

}  // namespace c2g
