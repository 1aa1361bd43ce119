// c2g robot show FILE: what the planner makes of a robot file: the chain, the planned and fixed joints, the capsules
// and the volume each adds over its shape, self-collision pairs (and the pairs left out, with why), the reach, and a
// PNG of the capsules in a few poses.
#include <cmath>
#include <iomanip>
#include <iostream>

#include "c2g/robot/robot_model.hpp"
#include "c2g/robot/serial_arm.hpp"
#include "commands.hpp"
#include "render.hpp"
#include "scene_options.hpp"

namespace c2g::tool {

namespace {

double capsule_volume(const SerialArm::Body& b) {
  const double len = (b.b - b.a).norm(), r = b.radius;
  return M_PI * r * r * len + 4.0 / 3.0 * M_PI * r * r * r;
}

void show(const RobotModel& robot) {
  std::cout << std::fixed << std::setprecision(4);
  std::cout << "kind " << robot.kind() << ", " << robot.dof() << " planned joints, C-map cells";
  for (int n : robot.cmap_cells()) std::cout << ' ' << n;
  std::cout << "\n";
  const auto* arm = dynamic_cast<const SerialArm*>(&robot);
  if (arm) {
    const auto& d = arm->description();
    std::cout << "planned joints (C-map axis, axis in the joint frame, limits rad):\n";
    for (const auto& j : d.joints)
      std::cout << "  q" << j.q_index << ' ' << j.name << "  axis " << j.axis.transpose() << "  ["
                << d.limits[static_cast<std::size_t>(j.q_index)].min << ", "
                << d.limits[static_cast<std::size_t>(j.q_index)].max << "]\n";
    std::cout << "fixed joints:" << (d.fixed.empty() ? " none" : "") << "\n";
    for (const auto& [name, v] : d.fixed) std::cout << "  " << name << " = " << v << "\n";
    std::cout << "capsules (link, moves with, length m, radius m, covers, added volume over the shape):\n";
    for (std::size_t i = 0; i < d.bodies.size(); ++i) {
      const auto& b = d.bodies[i];
      const double cv = capsule_volume(b);
      std::cout << "  " << i << ' ' << b.link << "  "
                << (b.frame < 0 ? std::string("base")
                                : "q" + std::to_string(d.joints[static_cast<std::size_t>(b.frame)].q_index))
                << "  " << (b.b - b.a).norm() << "  " << b.radius << "  " << b.shape << "  +" << std::setprecision(1)
                << (b.shape_volume > 0 ? 100 * (cv - b.shape_volume) / b.shape_volume : 0.0) << "%"
                << std::setprecision(4) << "\n";
    }
    std::cout << "self-collision pairs:" << (d.self_pairs.empty() ? " none" : "") << "\n";
    for (const auto& [i, k] : d.self_pairs)
      std::cout << "  " << d.bodies[static_cast<std::size_t>(i)].link << " - "
                << d.bodies[static_cast<std::size_t>(k)].link << "\n";
    std::cout << "left out of self-collision:" << (d.excluded.empty() ? " none" : "") << "\n";
    for (const auto& e : d.excluded) std::cout << "  " << e.link_a << " - " << e.link_b << ": " << e.why << "\n";
    std::cout << "table: " << (robot.has_table() ? "z = " + std::to_string(robot.table_z()) + " m" : "none") << "\n";
  }
  Eigen::Vector3d lo, hi;
  robot.reach_box(&lo, &hi);
  std::cout << "reach box (m): [" << lo.transpose() << "] .. [" << hi.transpose() << "]\n";
}

}  // namespace

void register_robot(CLI::App& app, Registry& reg) {
  auto* robot_cmd = app.add_subcommand("robot", "inspect robot files");
  robot_cmd->require_subcommand(1);
  auto* cmd = robot_cmd->add_subcommand("show", "print the chain, joints, capsules and self-collision pairs");
  auto file = std::make_shared<std::string>(), png = std::make_shared<std::string>();
  cmd->add_option("robot", *file, "robot file or shipped name")->required();
  cmd->add_option("--png", *png, "write a picture of the capsules in four poses to this PNG");
  auto packages = std::make_shared<std::vector<std::string>>();
  cmd->add_option("--package-path", *packages, "folder holding a URDF's package:// packages (repeatable)");
  reg.push_back({cmd, [=] {
                   use_package_paths(packages.get());
                   auto robot = load_robot(*file);
                   show(*robot);
                   if (!png->empty()) {
                     std::vector<Config> poses;
                     for (double f : {0.5, 0.3, 0.7, 0.15}) {
                       Config q(robot->dof());
                       for (int j = 0; j < q.size(); ++j) {
                         const auto& l = robot->limits()[static_cast<std::size_t>(j)];
                         q[j] = l.min + (j % 2 ? 1 - f : f) * (l.max - l.min);
                       }
                       poses.push_back(q);
                     }
                     render().robot(*png, *robot, poses, *file + ": capsules in four poses");
                     std::cout << "wrote " << *png << "\n";
                   }
                   return 0;
                 }});
}

}  // namespace c2g::tool
