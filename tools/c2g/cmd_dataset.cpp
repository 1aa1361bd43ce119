// c2g dataset: writes random workspaces from a seed, as the trainer generates them: overhead PNG images for the
// planar arm, OctoMap .bt files of boxes on the table for arm3. Used for demos, tests and benchmarks.
#include <octomap/octomap.h>

#include <filesystem>
#include <iostream>

#include "c2g/common/image_codec.hpp"
#include "c2g/common/progress.hpp"
#include "c2g/common/status.hpp"
#include "c2g/learning/dataset.hpp"
#include "commands.hpp"

namespace c2g::tool {

namespace {

void write_octomap(const Workspace& ws, double resolution, const std::string& path) {
  octomap::OcTree tree(resolution);
  ws.for_each_occupied([&](int x, int y, int z) {
    Eigen::Vector3d lo, hi;
    ws.box(x, y, z, &lo, &hi);
    // Every OctoMap voxel whose centre lies inside the box.
    for (double cz = std::floor(lo.z() / resolution) * resolution + resolution / 2; cz < hi.z(); cz += resolution)
      for (double cy = std::floor(lo.y() / resolution) * resolution + resolution / 2; cy < hi.y(); cy += resolution)
        for (double cx = std::floor(lo.x() / resolution) * resolution + resolution / 2; cx < hi.x(); cx += resolution)
          if (cx >= lo.x() && cy >= lo.y() && cz >= lo.z())
            tree.updateNode(octomap::point3d(static_cast<float>(cx), static_cast<float>(cy), static_cast<float>(cz)),
                            true);
  });
  tree.updateInnerOccupancy();
  if (!tree.writeBinary(path)) throw InputError("cannot write " + path);
}

}  // namespace

void register_dataset(CLI::App& app, Registry& reg) {
  auto* cmd =
      app.add_subcommand("dataset", "write random workspaces (PNG for planar, OctoMap .bt for arm3) from a seed");
  auto robot = std::make_shared<std::string>(), out = std::make_shared<std::string>();
  auto count = std::make_shared<int>(10), side = std::make_shared<int>(256);
  auto seed = std::make_shared<std::uint64_t>(7);
  auto res = std::make_shared<double>(0.02);
  cmd->add_option("--robot", *robot, "robot description")->required();
  cmd->add_option("--out", *out, "output directory")->required();
  cmd->add_option("--count", *count, "number of workspaces")->capture_default_str();
  cmd->add_option("--seed", *seed, "seed")->capture_default_str();
  cmd->add_option("--side", *side, "pixels per side (1 m x 1 m)")->capture_default_str();
  cmd->add_option("--resolution", *res, "arm3: OctoMap resolution (m)")->capture_default_str();
  reg.push_back({cmd, [=] {
                   auto r = load_robot(*robot);
                   std::filesystem::create_directories(*out);
                   DatasetOptions opt;
                   opt.image_side = *side;
                   Progress bar("dataset", static_cast<std::size_t>(*count));
                   for (int i = 0; i < *count; ++i) {
                     std::seed_seq seq{static_cast<std::uint32_t>(*seed), static_cast<std::uint32_t>(i)};
                     std::mt19937_64 rng(seq);
                     char name[64];
                     if (r->dof() == 2) {
                       std::snprintf(name, sizeof name, "/ws%04d.png", i);
                       const auto img = random_workspace_image(*r, *side, opt.narrow_share, rng);
                       write_png(*out + name, img.data(), *side, *side, 1, 8, static_cast<std::size_t>(*side));
                     } else {
                       std::snprintf(name, sizeof name, "/ws%04d.bt", i);
                       write_octomap(random_workspace(*r, opt, rng), *res, *out + name);
                     }
                     bar.update(static_cast<std::size_t>(i + 1));
                   }
                   bar.finish();
                   return 0;
                 }});
}

}  // namespace c2g::tool
