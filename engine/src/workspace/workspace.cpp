#include "c2g/workspace/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "c2g/common/status.hpp"
#include "c2g/common/types.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g {

void Workspace::box(int x, int y, int z, Eigen::Vector3d* lo, Eigen::Vector3d* hi) const {
  *lo = origin + Eigen::Vector3d(x * voxel.x(), y * voxel.y(), z * voxel.z());
  *hi = *lo + voxel;
}

std::size_t Workspace::occupied_count() const {
  return static_cast<std::size_t>(std::count_if(occupied.begin(), occupied.end(), [](uint8_t v) { return v != 0; }));
}

std::string Workspace::fingerprint() const {
  std::string s;
  auto put = [&s](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  put(origin.data(), sizeof(double) * 3);
  put(voxel.data(), sizeof(double) * 3);
  put(size.data(), sizeof(int) * 3);
  put(occupied.data(), occupied.size());
  return s;
}

std::vector<uint8_t> read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError("cannot open " + path);
  const auto size = static_cast<std::size_t>(in.tellg());
  if (size == 0) throw InputError(path + " is empty");
  if (size > kMaxInputBytes)
    throw InputError(path + " is " + std::to_string(size) + " bytes, above the limit of " +
                     std::to_string(kMaxInputBytes));
  std::vector<uint8_t> bytes(size);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!in) throw InputError("failed reading " + path);
  return bytes;
}

std::string guess_workspace_kind(const std::string& name) {
  auto ends = [&](const std::string& ext) {
    if (name.size() < ext.size()) return false;
    std::string tail = name.substr(name.size() - ext.size());
    std::transform(tail.begin(), tail.end(), tail.begin(), ::tolower);
    return tail == ext;
  };
  if (ends(".bt") || ends(".ot")) return "octomap";
  if (ends(".depth.png") || ends("_depth.png")) return "depth";
  return "image";
}

std::shared_ptr<const RobotModel> place_robot(std::shared_ptr<const RobotModel> robot, const WorkspaceSpec& spec) {
  if (!spec.robot.base) return robot;
  const Vec3& base = *spec.robot.base;
  // As a robot file's base is checked (a NaN base from a request made NaN capsules: fuzzing).
  for (int a = 0; a < 3; ++a) {
    if (!(std::abs(base[static_cast<std::size_t>(a)]) <= kMaxCoordinate)) {
      std::ostringstream os;
      os << "the robot base's "
         << "xyz"[a] << " = " << base[static_cast<std::size_t>(a)] << " m is not a number within " << kMaxCoordinate
         << " m of the origin";
      throw InputError(os.str());
    }
  }
  return robot->at_base(Eigen::Vector3d(base[0], base[1], base[2]));
}

namespace {

// Every source's grid must lie within kMaxCoordinate of the origin, with positive finite voxels.
void check_extent(const Workspace& ws, const std::string& name) {
  const Eigen::Vector3d far = ws.origin + ws.voxel.cwiseProduct(ws.size.cast<double>());
  for (int a = 0; a < 3; ++a) {
    if (!(ws.voxel[a] > 0) || !std::isfinite(ws.voxel[a]))
      throw InputError(name + ": voxel edge " + std::to_string(ws.voxel[a]) + " m is not a positive number");
    for (double v : {ws.origin[a], far[a]}) {
      if (!(std::abs(v) <= kMaxCoordinate)) {
        std::ostringstream os;
        os << name << ": the workspace reaches " << v << " m along "
           << "xyz"[a] << "; at most " << kMaxCoordinate
           << " m from the origin is accepted (check the metres per pixel or the map's frame)";
        throw InputError(os.str());
      }
    }
  }
}

}  // namespace

PlacedWorkspace load_workspace(const std::vector<uint8_t>& bytes, std::shared_ptr<const RobotModel> robot,
                               const WorkspaceSpec& spec) {
  PlacedWorkspace out{place_robot(std::move(robot), spec), {}};
  const RobotModel& placed = *out.robot;
  const std::string kind = spec.kind.empty() ? guess_workspace_kind(spec.name) : spec.kind;
  if (kind == "image") {
    out.workspace = workspace_from_image(bytes, placed, spec.params, spec.name);
  } else if (kind == "depth") {
    out.workspace = workspace_from_depth(bytes, placed, spec.params, spec.name);
  } else if (kind == "octomap") {
    out.workspace = workspace_from_octomap(bytes, placed, spec.name);
  } else {
    throw InputError("unknown workspace kind '" + kind + "' (image, depth or octomap)");
  }
  check_extent(out.workspace, spec.name);
  return out;
}

}  // namespace c2g
