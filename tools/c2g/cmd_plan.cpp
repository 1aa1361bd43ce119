// c2g plan: plans one motion and prints the contract's JSON (or a one-line summary).
#include <iostream>

#include "backend.hpp"
#include "c2g/trajectory/verified_timing.hpp"
#include "commands.hpp"
#include "field_options.hpp"
#include "json_output.hpp"
#include "render.hpp"
#include "scene_options.hpp"

namespace c2g::tool {

namespace {
// "NAME=VALUE" pairs; throws InputError naming a malformed one.
PlannerSettings parse_settings(const std::vector<std::string>& items) {
  PlannerSettings out;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    char* end = nullptr;
    const double v = eq == std::string::npos ? 0 : std::strtod(item.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq == 0 || end == item.c_str() + eq + 1 || *end != '\0')
      throw InputError("--setting " + item + ": expected NAME=VALUE with a number, e.g. max_lazy_rounds=50");
    out[item.substr(0, eq)] = v;
  }
  return out;
}
}  // namespace

void register_plan(CLI::App& app, Registry& reg) {
  auto* cmd = app.add_subcommand("plan", "plan a verified motion from --start to --goal");
  auto so = std::make_shared<SceneOptions>();
  auto start = std::make_shared<std::string>(), goal = std::make_shared<std::string>();
  auto planner = std::make_shared<std::string>(kDefaultPlanner);
  auto json = std::make_shared<bool>(false), local = std::make_shared<bool>(false);
  auto timeout = std::make_shared<double>(kDefaultTimeoutS);
  auto seed = std::make_shared<unsigned>(PlanOptions().seed);
  auto png = std::make_shared<std::string>();
  auto timing = std::make_shared<bool>(false);
  auto topt = std::make_shared<TimingOptions>();
  auto settings = std::make_shared<std::vector<std::string>>();
  so->add(cmd, true);
  cmd->add_option("--start", *start, "start configuration a,b[,c] (radians)")->required();
  cmd->add_option("--goal", *goal, "goal configuration a,b[,c] (radians)")->required();
  cmd->add_option("--planner", *planner, planner_list())->capture_default_str();
  cmd->add_option("--timeout", *timeout, "seconds of the whole plan; every planner stops at it")->capture_default_str();
  cmd->add_option("--seed", *seed, "seed of every random step (rrt, rrtconnect, repairs); 0: random each call")
      ->capture_default_str();
  cmd->add_option("--setting", *settings,
                  "NAME=VALUE: a setting of the planner over its default (repeatable; docs/contract.md lists them)");
  cmd->add_option("--png", *png, "render the workspace, robot poses and C-map with the path to this PNG");
  cmd->add_flag("--timing", *timing, "time the path under the robot's joint velocity and acceleration limits");
  add_field_options(cmd, topt.get());
  cmd->add_flag("--json", *json, "print the result as JSON");
  cmd->add_flag("--local", *local, "plan in this process (default when no server is used)");
  // Without --local (and without --model, which only this process has) a running server plans; find_server
  // decides at once when none can be there and says on stderr which path plans.
  auto bo = std::make_shared<BackendOptions>();
  bo->add(cmd);
  reg.push_back({cmd, [=] {
                   PlanResult r;
                   LocalScene scene;
                   Config start_q, goal_q;  // for the picture
                   try {
                     PlanRequest req;
                     req.start = start_q = parse_config(*start, "--start");
                     req.goal = goal_q = parse_config(*goal, "--goal");
                     req.planner = *planner;
                     req.options.timeout_s = *timeout;
                     req.options.seed = *seed;
                     req.options.timing = *timing;
                     req.options.timing_options = *topt;
                     req.settings = parse_settings(*settings);
                     // Only the learned planners need the shipped model (loading it costs about 0.4 s).
                     so->use_default_model = planner_needs_model(*planner);
                     so->resolve();
                     auto backend = choose_backend(*so, *bo, !*local && !so->model_given(), "plan");
                     r = backend->plan(req);
                     if (!png->empty()) scene = backend->scene();
                     // A robot file of the user's own has no shipped model: say how to give one.
                     if (!backend->remote() && r.status == Status::kBadRequest && so->model.empty() &&
                         !backend->scene().learned && planner_needs_model(*planner))
                       r.message += " (give --model DIR, or a 'model:' key in " + so->robot + ")";
                   } catch (const NoServerError& e) {
                     r.status = Status::kTimeout;
                     r.message = e.what();
                     r.planner = *planner;
                   } catch (const InputError& e) {
                     r.status = Status::kBadRequest;
                     r.message = e.what();
                     r.planner = *planner;
                   }
                   if (*json) {
                     std::cout << to_json(r).dump() << std::endl;
                   } else if (r.status == Status::kOk) {
                     std::cout << "ok: " << r.planner << " " << r.trajectory.size() << " waypoints, length " << r.length
                               << " rad, " << r.time_ms["total"] << " ms" << (r.repaired ? " (repaired)" : "");
                     if (r.timed)
                       std::cout << "; timed: " << r.timed->duration << " s, " << r.timed->t.size() << " samples";
                     std::cout << "\n";
                   } else {
                     std::cerr << to_string(r.status) << ": " << r.message << "\n";
                   }
                   if (!png->empty() && scene.scene) {
                     render().scene(*png, *scene.scene, r.trajectory, goal_q, start_q, scene.learned.get());
                     if (r.timed) {
                       // Beside the scene: q(t), qd(t), qdd(t) with the limits.
                       const std::string stem = png->size() > 4 && png->substr(png->size() - 4) == ".png"
                                                    ? png->substr(0, png->size() - 4)
                                                    : *png;
                       const RobotModel& robot = scene.scene->robot();
                       std::vector<std::string> names;
                       for (int j = 0; j < robot.dof(); ++j) names.push_back(robot.joint_name(j));
                       render().timing(stem + "_timing.png", *r.timed, timing_rates(robot, *topt), names,
                                       r.planner + " path timed, " + std::to_string(r.timed->duration) + " s");
                     }
                   }
                   return r.status == Status::kOk ? 0 : 1;
                 }});
}

}  // namespace c2g::tool
