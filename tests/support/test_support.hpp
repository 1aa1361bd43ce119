#pragma once
// Helpers shared by the tests: the shipped robots, temporary directories, random scenes and free queries.
#include <memory>
#include <random>
#include <string>

#include "c2g/planning/planning_scene.hpp"
#include "c2g/robot/robot_model.hpp"

namespace c2g::test {

std::string source_path(const std::string& relative);                // path inside the repository
std::shared_ptr<RobotModel> shipped_robot(const std::string& name);  // "planar2" or "arm3"
std::string temp_dir();                                              // fresh, removed at exit
void write_file(const std::string& path, const std::string& bytes);
// A random workspace (as the trainer makes them) from a seed.
std::shared_ptr<PlanningScene> random_scene(const std::string& robot, std::uint64_t seed);
// A uniformly random configuration within the robot's joint limits (free or not).
Config random_config(const RobotModel& robot, std::mt19937_64& rng);
// A random free configuration in the component of `other` (or anywhere when other is empty).
Config random_free_config(PlanningScene& scene, std::mt19937_64& rng, const Config& other = Config());

// A random serial arm as a URDF and its robot file, written to `dir` (robot file path returned): `planned` revolute
// joints (2 or 3) with random axes (planar, yaw-pitch-pitch or oblique, by `layout` 0, 1, 2), random offsets and
// capsule radii, then `fixed_after` joints held at random values whose links are checked too; a table when
// `table` (the base 0.1 m above it).
std::string random_chain_robot(std::mt19937_64& rng, const std::string& dir, int planned, int fixed_after, int layout,
                               bool table, double radius_scale = 1.0);

}  // namespace c2g::test
