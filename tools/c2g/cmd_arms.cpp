// c2g arms: draws random serial arms of the family the joint-count models are trained on (or its wider held-out
// ranges) and writes each as a URDF and a robot file, for benchmarks and tests of arms no model has seen.
#include <iostream>

#include "c2g/robot/arm_family.hpp"
#include "commands.hpp"

namespace c2g::tool {

void register_arms(CLI::App& app, Registry& reg) {
  auto* cmd = app.add_subcommand("arms", "draw random arms (URDF + robot file each) of the joint-count models' family");
  struct Args {
    int joints = 2, count = 8;
    std::uint64_t seed = 1;
    bool held_out = false;
    std::string out;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--joints", a->joints, "planned joints: 2 (planar, overhead image) or 3 (yaw-pitch-pitch, table)")
      ->check(CLI::IsMember({2, 3}))
      ->capture_default_str();
  cmd->add_option("--count", a->count, "arms to draw")->capture_default_str();
  cmd->add_option("--seed", a->seed,
                  "stream of arms (models/joints-2 and -3 trained on 11 and 12, validated on 900011 and 900012)")
      ->capture_default_str();
  cmd->add_flag("--held-out", a->held_out, "the held-out ranges, wider than training in every parameter");
  cmd->add_option("--out", a->out, "folder for <name>.urdf, <name>.yaml and arms.csv")->required();
  reg.push_back({cmd, [a] {
                   const auto files = write_arms(arm_family(a->joints, a->held_out), a->seed, a->count, a->out);
                   for (const auto& f : files) std::cout << f << "\n";
                   return 0;
                 }});
}

}  // namespace c2g::tool
