// c2g render: plans (or just loads) and renders the scene: workspace, robot poses, C-map, cost-to-go, path.
#include <iostream>

#include "commands.hpp"
#include "render.hpp"
#include "scene_options.hpp"

namespace c2g::tool {

void register_render(CLI::App& app, Registry& reg) {
  auto* cmd = app.add_subcommand("render", "render workspace, robot poses, C-map and cost-to-go with a planned path");
  auto so = std::make_shared<SceneOptions>();
  auto start = std::make_shared<std::string>(), goal = std::make_shared<std::string>();
  auto planner = std::make_shared<std::string>("astar"), out = std::make_shared<std::string>();
  so->add(cmd, true);
  cmd->add_option("--start", *start, "start configuration (omit to render the C-map only)");
  cmd->add_option("--goal", *goal, "goal configuration");
  cmd->add_option("--planner", *planner, "planner for the path")->capture_default_str();
  cmd->add_option("--out", *out, "output PNG")->required();
  reg.push_back({cmd, [=] {
                   auto scene = so->load();
                   Path path;
                   Config g, s;
                   if (!goal->empty()) g = parse_config(*goal, "--goal");
                   if (!start->empty()) s = parse_config(*start, "--start");
                   if (!start->empty() && !goal->empty()) {
                     PlanRequest req;
                     req.start = s;
                     req.goal = g;
                     req.planner = *planner;
                     const PlanResult r = scene.plan(req);
                     std::cerr << to_string(r.status) << " " << r.message << "\n";
                     path = r.trajectory;
                   }
                   render().scene(*out, *scene.scene, path, g, s, scene.learned.get());
                   return 0;
                 }});
}

}  // namespace c2g::tool
