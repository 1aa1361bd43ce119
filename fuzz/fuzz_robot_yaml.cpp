// Robot files: YAML text through the robot parser; a robot it accepts must then give finite bodies at its joint
// limits and a reach box, and an overhead image and an OctoMap (a voxel grid over its reach) must load under it
// or be refused in field terms (what a load request does next).
// Seeds: the shipped robot files and variants.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "c2g/workspace/workspace_source.hpp"
#include "fuzz_util.hpp"

using namespace c2g;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::vector<uint8_t> octomap = read_file_bytes(fuzz::source_path("fuzz/corpus/octomap/box.bt"));
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::expect_clean([&] {
    const auto robot = parse_robot_yaml(text, "fuzz.yaml");
    Config q(robot->dof());
    for (int j = 0; j < robot->dof(); ++j) q[j] = robot->limits()[j].min;
    for (const auto& c : robot->bodies(q))
      if (!c.a.allFinite() || !c.b.allFinite() || !std::isfinite(c.radius)) std::abort();
    Eigen::Vector3d lo, hi;
    robot->reach_box(&lo, &hi);
    robot->self_or_table_collision(q);
    SourceParams opt;
    opt.extrude = 0.1;
    const std::vector<uint8_t> gray(16 * 16, 255);
    workspace_from_gray(gray, 16, 16, *robot, opt, "fuzz");
    workspace_from_octomap(octomap, *robot, "box.bt");
  });
  return 0;
}
