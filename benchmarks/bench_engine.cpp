// Google Benchmark of the engine: C-map builders (fast table sweep vs FCL reference) and planner times on the
// same queries. Run: build/bin/bench_engine [--benchmark_filter=...]
#include <benchmark/benchmark.h>
#include <octomap/octomap.h>

#include <chrono>
#include <sstream>

#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/cmap/distance_field.hpp"
#include "c2g/costtogo/dijkstra.hpp"
#include "c2g/learning/dataset.hpp"
#include "c2g/learning/learned_context.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/trajectory/verified_timing.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g {
namespace {

std::shared_ptr<RobotModel> robot(const std::string& name) {
  return load_robot(std::string(C2G_SOURCE_DIR) + "/models/robots/" + name + ".yaml");
}

// planar2: a 256 x 256 overhead image (1 m, as the contract's example).
Workspace planar_image(const RobotModel& r) {
  std::mt19937_64 rng(42);
  const auto img = random_workspace_image(r, 256, 0.5, rng);
  SourceParams opt;
  opt.mpp = 1.0 / 256;
  return workspace_from_gray(img, 256, 256, r, opt, "bench");
}

// arm3: boxes on the table stored as an OctoMap at 2 cm, read back through the OctoMap source.
Workspace arm3_octomap(const RobotModel& r) {
  std::mt19937_64 rng(43);
  DatasetOptions opt;
  const Workspace boxes = random_workspace(r, opt, rng);
  octomap::OcTree tree(0.02);
  boxes.for_each_occupied([&](int x, int y, int z) {
    Eigen::Vector3d lo, hi;
    boxes.box(x, y, z, &lo, &hi);
    const Eigen::Vector3d c = (lo + hi) / 2;
    tree.updateNode(octomap::point3d(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())),
                    true);
  });
  std::ostringstream out;
  tree.writeBinaryConst(out);
  const std::string s = out.str();
  return workspace_from_octomap({s.begin(), s.end()}, r, "bench");
}

void BM_CMapFast(benchmark::State& state, const std::string& name) {
  auto r = robot(name);
  const Workspace ws = name == "planar2" ? planar_image(*r) : arm3_octomap(*r);
  CMapTables tables;
  build_cmap_fast(*r, ws, &tables);  // the per-robot table is built once, outside the timing
  for (auto _ : state) benchmark::DoNotOptimize(build_cmap_fast(*r, ws, &tables));
  state.counters["cells"] = static_cast<double>(empty_cmap(*r).total());
}

void BM_CMapReference(benchmark::State& state, const std::string& name) {
  auto r = robot(name);
  const Workspace ws = name == "planar2" ? planar_image(*r) : arm3_octomap(*r);
  const CollisionChecker checker(r, ws);
  for (auto _ : state) benchmark::DoNotOptimize(build_cmap_reference(*r, checker));
}

void BM_CMapTableBuild(benchmark::State& state, const std::string& name) {
  auto r = robot(name);
  const Workspace ws = name == "planar2" ? planar_image(*r) : arm3_octomap(*r);
  for (auto _ : state) benchmark::DoNotOptimize(CMapTable(*r, ws).memory_bytes());
  state.counters["table_MB"] = static_cast<double>(CMapTable(*r, ws).memory_bytes()) / 1e6;
}

// Connected components of a C-map (part of every scene's first query: they prove `unreachable`).
void BM_Components(benchmark::State& state, const std::string& name) {
  auto r = robot(name);
  const CMap cmap = make_sample(*r, DatasetOptions{}, 4242, 0).cmap;
  for (auto _ : state) benchmark::DoNotOptimize(connected_components(cmap));
}

// The learned model's per-workspace encoding (the cold cost beyond the C-map): the shipped model on a C-map of
// the training family, in Eigen on one thread.
void BM_Encode(benchmark::State& state, const std::string& name) {
  auto r = robot(name);
  const auto model = LearnedModel::load(std::string(C2G_SOURCE_DIR) + "/models/" + name, *r);
  const CMap cmap = make_sample(*r, DatasetOptions{}, 4242, 0).cmap;
  for (auto _ : state) benchmark::DoNotOptimize(model->encode(cmap));
}

// The generated cost-to-go MLP, the descent's inner loop: one value, and one value with its gradient.
void BM_C2GFunction(benchmark::State& state, const std::string& name, bool gradient) {
  auto r = robot(name);
  const auto model = LearnedModel::load(std::string(C2G_SOURCE_DIR) + "/models/" + name, *r);
  std::mt19937_64 rng(5);
  auto scene = std::make_shared<const PlanningScene>(r, random_workspace(*r, DatasetOptions{}, rng));
  const LearnedContext learned(scene, model);
  const auto f = learned.function(random_free_config(*scene, rng));
  const Config q = random_free_config(*scene, rng);
  Eigen::VectorXd grad;
  for (auto _ : state) benchmark::DoNotOptimize(gradient ? f->value_and_gradient(q, &grad) : f->value(q));
}

// A new goal's cost-to-go function on an encoded workspace (what a warm query with a goal not seen before pays
// beyond its descent): the goal head of the shipped model, one goal at a time.
void BM_GoalFunction(benchmark::State& state, const std::string& name) {
  auto r = robot(name);
  const auto model = LearnedModel::load(std::string(C2G_SOURCE_DIR) + "/models/" + name, *r);
  std::mt19937_64 rng(5);
  const PlanningScene scene(r, random_workspace(*r, DatasetOptions{}, rng));
  const auto enc = model->encode(scene.cmap(), Termination());
  std::vector<Config> goals;
  for (int k = 0; k < 64; ++k) goals.push_back(random_free_config(scene, rng));
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model->function(*enc, goals[k++ % goals.size()]));
}

// A 0.2 ms budget on a new workspace (the scene is made outside the timing; its C-map, components and the network's
// encoding are not): the time to the answer, which should be within the budget + 1 ms for every planner. The grid
// geometry's C-map table is built once before (a process's first workspace of a geometry pays for it).
void BM_ColdDeadline(benchmark::State& state, const std::string& name, const std::string& planner) {
  auto r = robot(name);
  const auto model = LearnedModel::load(std::string(C2G_SOURCE_DIR) + "/models/" + name, *r);
  auto tables = std::make_shared<CMapTables>();
  std::mt19937_64 rng(7);
  build_cmap_fast(*r, random_workspace(*r, DatasetOptions{}, rng), tables.get());
  double over = 0, n = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const Workspace ws = random_workspace(*r, DatasetOptions{}, rng);
    // The query comes from a twin scene: picking free configurations builds the C-map of the scene it uses.
    const PlanningScene twin(r, ws, tables);
    auto scene = std::make_shared<const PlanningScene>(r, ws, tables);
    const LearnedContext learned(scene, model);
    PlanRequest req;
    req.start = random_free_config(twin, rng);
    req.goal = random_free_config(twin, rng);
    req.planner = planner;
    req.options.timeout_s = 0.0002;
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(scene->plan(req, &learned));
    over += std::chrono::steady_clock::now() - t0 > std::chrono::microseconds(1200);
    ++n;
  }
  state.counters["share_over_1.2ms"] = over / n;
}

// Warm planner times on fixed random queries of one planar workspace (C-map cached in the scene).
void BM_Planner(benchmark::State& state, const std::string& planner) {
  auto r = robot("planar2");
  auto scene = std::make_shared<PlanningScene>(r, planar_image(*r));
  std::mt19937_64 rng(7);
  std::vector<PlanRequest> reqs;
  for (int k = 0; k < 16; ++k) {
    PlanRequest q;
    q.start = random_free_config(*scene, rng);
    q.goal = random_free_config(*scene, rng,
                                scene->components()[static_cast<std::size_t>(scene->snap_to_free_cell(q.start))]);
    q.planner = planner;
    reqs.push_back(q);
  }
  std::size_t i = 0, ok = 0, n = 0;
  for (auto _ : state) {
    ok += scene->plan(reqs[i++ % reqs.size()]).status == Status::kOk;
    ++n;
  }
  state.counters["success"] = static_cast<double>(ok) / static_cast<double>(n);
}

// The checker's set-up: FCL's box tree plus the distance field (both modes build the field; kExactOnly skips using it).
void BM_CheckerBuild(benchmark::State& state, const std::string& name) {
  auto r = robot(name);
  const Workspace ws = name == "planar2" ? planar_image(*r) : arm3_octomap(*r);
  for (auto _ : state) benchmark::DoNotOptimize(CollisionChecker(r, ws));
}

void BM_DistanceField(benchmark::State& state, const std::string& name) {
  auto r = robot(name);
  const Workspace ws = name == "planar2" ? planar_image(*r) : arm3_octomap(*r);
  for (auto _ : state) benchmark::DoNotOptimize(DistanceField(ws));
}

// Random segments of 0.1 rad in every joint direction from random free states: the certified checker (distance field
// far from contact, exact distances near it) against exact distances at every advancement step, on the same segments.
void BM_Segment(benchmark::State& state, const std::string& name, CollisionChecker::Mode mode) {
  auto r = robot(name);
  const Workspace ws = name == "planar2" ? planar_image(*r) : arm3_octomap(*r);
  const CollisionChecker checker(r, ws, mode);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(0, 1);
  std::vector<std::pair<Config, Config>> segments;
  while (segments.size() < 256) {
    Config a(r->dof()), d(r->dof());
    for (int j = 0; j < a.size(); ++j) {
      const auto& l = r->limits()[static_cast<std::size_t>(j)];
      a[j] = l.min + 0.05 + uni(rng) * (l.max - l.min - 0.1);
      d[j] = uni(rng) - 0.5;
    }
    if (!checker.in_collision(a)) segments.push_back({a, a + 0.1 * d / d.cwiseAbs().maxCoeff()});
  }
  std::size_t i = 0, free = 0;
  for (auto _ : state) {
    const auto& [a, b] = segments[i++ % segments.size()];
    free += checker.segment_free(a, b);
  }
  state.counters["free_share"] = static_cast<double>(free) / static_cast<double>(std::max<std::size_t>(1, i));
}

// Timing of verified paths (issue 21): 16 smoothed A* paths of random queries on one workspace, each timed by
// time_verified_path (its arcs checked, the phase-plane solve, samples every 0.01 s). `phase` = solver: the solve and
// sampling alone, on the same blended paths.
void BM_Timing(benchmark::State& state, const std::string& name, bool solver_only) {
  auto r = robot(name);
  auto scene = std::make_shared<PlanningScene>(r, name == "planar2" ? planar_image(*r) : arm3_octomap(*r));
  std::mt19937_64 rng(11);
  std::vector<Path> paths;
  std::size_t waypoints = 0;
  for (int tries = 0; paths.size() < 16 && tries < 200; ++tries) {
    PlanRequest q;
    q.start = random_free_config(*scene, rng);
    q.goal = random_free_config(*scene, rng,
                                scene->components()[static_cast<std::size_t>(scene->snap_to_free_cell(q.start))]);
    q.planner = "astar";
    const PlanResult res = scene->plan(q);
    if (res.status != Status::kOk || res.trajectory.size() < 3) continue;  // a bend: a corner to blend
    paths.push_back(res.trajectory);
    waypoints += res.trajectory.size();
  }
  const TimingOptions opt;
  const JointRates rates = timing_rates(*r, opt);
  std::vector<BlendedPath> blended;
  for (const auto& p : paths) blended.emplace_back(p, std::vector<double>(p.size(), opt.path_tolerance));
  std::size_t i = 0;
  double samples = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % paths.size();
    if (solver_only) {
      samples += static_cast<double>(time_optimal(blended[k], rates, opt.sample_period).t.size());
    } else {
      samples += static_cast<double>(time_verified_path(paths[k], scene->checker(), opt).timed.t.size());
    }
  }
  state.counters["waypoints"] = static_cast<double>(waypoints) / static_cast<double>(paths.size());
  state.counters["samples"] = samples / static_cast<double>(std::max<std::size_t>(1, i));
}

BENCHMARK_CAPTURE(BM_Timing, planar2_verified, std::string("planar2"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Timing, planar2_solver, std::string("planar2"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Timing, arm3_verified, std::string("arm3"), false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Timing, arm3_solver, std::string("arm3"), true)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CheckerBuild, planar2_256px, std::string("planar2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CheckerBuild, arm3_octomap, std::string("arm3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DistanceField, planar2_256px, std::string("planar2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_DistanceField, arm3_octomap, std::string("arm3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Segment, planar2_certified, std::string("planar2"), CollisionChecker::Mode::kCertified)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Segment, planar2_exact_only, std::string("planar2"), CollisionChecker::Mode::kExactOnly)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Segment, arm3_certified, std::string("arm3"), CollisionChecker::Mode::kCertified)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Segment, arm3_exact_only, std::string("arm3"), CollisionChecker::Mode::kExactOnly)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_CMapFast, planar2_256px, std::string("planar2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CMapReference, planar2_256px, std::string("planar2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CMapTableBuild, planar2_256px, std::string("planar2"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_CMapFast, arm3_octomap, std::string("arm3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CMapReference, arm3_octomap, std::string("arm3"))->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_CMapTableBuild, arm3_octomap, std::string("arm3"))->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_Components, planar2, std::string("planar2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Components, arm3, std::string("arm3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Encode, planar2, std::string("planar2"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Encode, arm3, std::string("arm3"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdDeadline, planar2_c2g, std::string("planar2"), std::string("c2g"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(50);
BENCHMARK_CAPTURE(BM_ColdDeadline, planar2_astar, std::string("planar2"), std::string("astar"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(50);
BENCHMARK_CAPTURE(BM_ColdDeadline, planar2_rrtconnect, std::string("planar2"), std::string("rrtconnect"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(50);
BENCHMARK_CAPTURE(BM_ColdDeadline, arm3_c2g, std::string("arm3"), std::string("c2g"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(50);
BENCHMARK_CAPTURE(BM_ColdDeadline, arm3_astar, std::string("arm3"), std::string("astar"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(50);
BENCHMARK_CAPTURE(BM_ColdDeadline, arm3_rrtconnect, std::string("arm3"), std::string("rrtconnect"))
    ->Unit(benchmark::kMillisecond)
    ->Iterations(50);
BENCHMARK_CAPTURE(BM_GoalFunction, planar2, std::string("planar2"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_GoalFunction, arm3, std::string("arm3"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_C2GFunction, planar2_value, std::string("planar2"), false);
BENCHMARK_CAPTURE(BM_C2GFunction, planar2_gradient, std::string("planar2"), true);
BENCHMARK_CAPTURE(BM_C2GFunction, arm3_value, std::string("arm3"), false);
BENCHMARK_CAPTURE(BM_C2GFunction, arm3_gradient, std::string("arm3"), true);
BENCHMARK_CAPTURE(BM_Planner, astar, std::string("astar"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Planner, astar_lazy, std::string("astar-lazy"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Planner, dijkstra, std::string("dijkstra"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Planner, rrtconnect, std::string("rrtconnect"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Planner, rrt, std::string("rrt"))->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace c2g

BENCHMARK_MAIN();
