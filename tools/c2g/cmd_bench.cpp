// c2g bench: the paper's protocol. Random held-out workspaces x random feasible queries, every planner in the same
// run, cold (new workspace) and warm (cached workspace) regimes; results.csv, summary.md and plots.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "bench_report.hpp"
#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/common/progress.hpp"
#include "c2g/common/status.hpp"
#include "c2g/common/timer.hpp"
#include "c2g/costtogo/dijkstra.hpp"
#include "c2g/learning/dataset.hpp"
#include "c2g/learning/learned_context.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/robot/robot_files.hpp"
#include "commands.hpp"

namespace c2g::tool {

namespace {

std::string phase_times(const PlanResult& r) {
  std::ostringstream out;
  out.precision(4);
  for (const auto& [name, ms] : r.time_ms)
    if (name != "total") out << (out.tellp() > 0 ? " " : "") << name << '=' << ms;
  return out.str();
}

struct Query {
  Config start, goal;
  double optimum;
  bool straight;  // the straight segment start -> goal is free
};

std::vector<Query> make_queries(PlanningScene& scene, int count, std::mt19937_64& rng) {
  std::vector<Query> out;
  const CMap& m = scene.cmap();
  for (int k = 0; k < count; ++k) {
    Query q;
    q.start = random_free_config(scene, rng);
    const long s = scene.snap_to_free_cell(q.start);
    q.goal = random_free_config(scene, rng, scene.components()[static_cast<std::size_t>(s)]);
    const long g = scene.snap_to_free_cell(q.goal);
    const CostField f = dijkstra(m, static_cast<std::size_t>(g));
    q.optimum = f.cost[static_cast<std::size_t>(s)] + (q.start - m.center(static_cast<std::size_t>(s))).norm() +
                (q.goal - m.center(static_cast<std::size_t>(g))).norm();
    q.straight = scene.checker().segment_free(q.start, q.goal);
    out.push_back(q);
  }
  return out;
}

}  // namespace

void register_bench(CLI::App& app, Registry& reg) {
  auto* cmd = app.add_subcommand("bench", "benchmark every planner on random held-out workspaces (paper protocol)");
  struct Args {
    std::string robot, model, out, planners = "c2g,c2g-raw,dijkstra,astar,astar-lazy,rrt,rrtconnect";
    int workspaces = 200, queries = 50;
    std::uint64_t seed = 5000001;
    double timeout = 2.0;
    std::string shapes = "rects";
    bool quick = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--robot", a->robot, "robot description")->required();
  cmd->add_option("--model", a->model,
                  "trained model directory for c2g and c2g-raw (default: the robot's, or its joint count's)");
  cmd->add_option("--out", a->out, "output directory (results.csv, summary.md, *.png)")->required();
  cmd->add_option("--workspaces", a->workspaces, "random workspaces")->capture_default_str();
  cmd->add_option("--queries", a->queries, "random start/goal pairs per workspace")->capture_default_str();
  cmd->add_option("--seed", a->seed, "workspace seed (training used 1 and 2, validation 900001 and 900002)")
      ->capture_default_str();
  cmd->add_option("--planners", a->planners, "comma-separated planners")->capture_default_str();
  cmd->add_option("--timeout", a->timeout, "seconds per query for rrt and rrtconnect")->capture_default_str();
  cmd->add_option("--shapes", a->shapes, "obstacle family of the workspaces: rects, mixed, shapes")
      ->check(CLI::IsMember({"rects", "mixed", "shapes"}))
      ->capture_default_str();
  cmd->add_flag("--quick", a->quick, "3 workspaces x 5 queries (for tests)");
  reg.push_back(
      {cmd, [a] {
         if (a->quick) {
           a->workspaces = 3;
           a->queries = 5;
         }
         auto robot = load_robot(a->robot);
         std::vector<std::string> planners;
         std::stringstream ss(a->planners);
         for (std::string p; std::getline(ss, p, ',');) {
           if (!make_planner(p)) throw InputError("--planners: unknown planner '" + p + "'");
           planners.push_back(p);
         }
         std::shared_ptr<const LearnedModel> model;
         const bool learned = std::any_of(planners.begin(), planners.end(), planner_needs_model);
         if (a->model.empty() && learned) a->model = default_model_dir(resolve_robot_file(a->robot));
         if (!a->model.empty()) model = LearnedModel::load(a->model, *robot);
         for (const auto& p : planners)
           if (planner_needs_model(p) && !model)
             throw InputError("--planners includes " + p + ": give --model DIR (or leave it out of --planners)");
         std::filesystem::create_directories(a->out);
         auto tables = std::make_shared<CMapTables>();  // every workspace shares one grid geometry
         DatasetOptions data;
         data.shapes = a->shapes;
         std::vector<BenchRow> rows;
         Timer wall;
         Progress bar("bench " + robot->kind(), static_cast<std::size_t>(a->workspaces));
         for (int w = 0; w < a->workspaces; ++w) {
           std::seed_seq seq{static_cast<std::uint32_t>(a->seed), static_cast<std::uint32_t>(w)};
           std::mt19937_64 rng(seq);
           // A workspace too full for random free queries is drawn again from the same stream (reproducible).
           Workspace ws;
           std::vector<Query> queries;
           for (int attempt = 0; queries.empty(); ++attempt) {
             ws = random_workspace(*robot, data, rng);
             PlanningScene reference(robot, ws, tables);
             try {
               queries = make_queries(reference, a->queries, rng);
             } catch (const InputError&) {
               if (attempt >= 20) throw;
             }
           }
           for (const auto& p : planners) {
             // A new scene per planner: its first query pays for the C-map (and the encoding).
             const auto scene = std::make_shared<const PlanningScene>(robot, ws, tables);
             const auto learned =
                 planner_needs_model(p) ? std::make_shared<const LearnedContext>(scene, model) : nullptr;
             for (int k = 0; k < a->queries; ++k) {
               PlanRequest req;
               req.start = queries[static_cast<std::size_t>(k)].start;
               req.goal = queries[static_cast<std::size_t>(k)].goal;
               req.planner = p;
               req.options.timeout_s = a->timeout;
               const PlanResult r = scene->plan(req, learned.get());
               // Verified again here by the engine's checker, for every planner alike.
               const bool verified = r.trajectory.size() >= 2 && r.trajectory.front() == req.start &&
                                     r.trajectory.back() == req.goal && scene->checker().path_free(r.trajectory);
               rows.push_back({w, k, p, k == 0 ? "cold" : "warm", to_string(r.status), r.time_ms.at("total"), r.length,
                               verified, queries[static_cast<std::size_t>(k)].optimum,
                               r.time_ms.count("network") ? r.time_ms.at("network") : 0.0, r.message,
                               queries[static_cast<std::size_t>(k)].straight, phase_times(r)});
             }
           }
           bar.update(static_cast<std::size_t>(w + 1));
         }
         bar.finish();
         write_results_csv(a->out + "/results.csv", rows);
         BenchInfo info{robot->kind(),
                        "c2g bench --robot " + a->robot + (a->model.empty() ? "" : " --model " + a->model) +
                            " --workspaces " + std::to_string(a->workspaces) + " --queries " +
                            std::to_string(a->queries) + " --seed " + std::to_string(a->seed),
                        machine_description(),
                        "Debian 12: FCL 0.7, OMPL 1.5, OctoMap 1.9, Eigen 3.4 (the network too)",
                        model ? model->description() : "none",
                        a->seed,
                        a->workspaces,
                        a->queries,
                        wall.ms() / 1000};
         std::cout << write_summary(a->out, rows, info);
         return 0;
       }});
}

}  // namespace c2g::tool
