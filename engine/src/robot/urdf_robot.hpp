#pragma once
// Robot files that point at a URDF (README "Your robot"): the chain between two links, its planned joints, the fixed
// values of the others, the collision geometry covered by capsules.
#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>

#include "c2g/robot/robot_model.hpp"
#include "yaml_reader.hpp"

namespace c2g {

// `root` is the robot file (with an `urdf:` key), `source` its path (the URDF and meshes are found relative to its
// folder). Throws InputError naming the key or the URDF element that is wrong.
// The capsule that load_urdf_robot() puts around a mesh's vertices: on their principal axis, containing every one.
Capsule capsule_around(const std::vector<Eigen::Vector3d>& points);

// With `files_root`, every file read (the URDF, each mesh) must lie inside that folder.
std::shared_ptr<RobotModel> load_urdf_robot(const YAML::Node& root, const Reader& r, const std::string& source,
                                            const std::string& files_root = "");

}  // namespace c2g
