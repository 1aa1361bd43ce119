// Every planner returns verified paths on random workspaces; verification rejects a planted collision; every bad
// query gets its status.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <queue>
#include <sstream>

#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/costtogo/dijkstra.hpp"
#include "c2g/learning/learned_context.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/planning/planner.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "reference_check.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

struct Case {
  std::string robot;
  std::uint64_t seed;
  int queries;
};

class EveryClassicalPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryClassicalPlanner, ReturnsVerifiedPathsOnRandomWorkspaces) {
  const std::string planner = GetParam();
  int ok = 0, total = 0;
  for (const Case& c : {Case{"planar2", 101, 4}, Case{"planar2", 102, 4}, Case{"arm3", 103, 2}}) {
    auto scene = test::random_scene(c.robot, c.seed);
    const test::ReferenceCheck reference(scene->robot_ptr(), scene->workspace());
    std::mt19937_64 rng(c.seed);
    for (int k = 0; k < c.queries; ++k) {
      PlanRequest req;
      req.start = test::random_free_config(*scene, rng);
      req.goal = test::random_free_config(*scene, rng, req.start);
      req.planner = planner;
      req.options.timeout_s = 10;
      const PlanResult r = scene->plan(req);
      ++total;
      ASSERT_TRUE(r.status == Status::kOk || r.status == Status::kTimeout) << to_string(r.status) << ": " << r.message;
      if (r.status != Status::kOk) continue;
      ++ok;
      EXPECT_TRUE(r.verified);
      ASSERT_GE(r.trajectory.size(), 2u);
      EXPECT_EQ(r.trajectory.front(), req.start);
      EXPECT_EQ(r.trajectory.back(), req.goal);
      EXPECT_NEAR(r.length, path_length(r.trajectory), 1e-9);
      // Independent re-check: FCL alone at states 0.25 mm apart.
      EXPECT_TRUE(reference.path_free(r.trajectory));
      // No path is shorter than the straight line.
      EXPECT_GE(r.length, (req.goal - req.start).norm() - 1e-9);
    }
  }
  EXPECT_GE(ok, total - 1) << planner << " solved too few feasible queries";
}

INSTANTIATE_TEST_SUITE_P(Planners, EveryClassicalPlanner,
                         ::testing::Values("dijkstra", "astar", "astar-lazy", "rrt", "rrtconnect"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (auto& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

// Shortest path over the C-map graph whose edges (straight segments between free cell centres) all pass the exact
// checker, in double precision: the graph the lazy grid searches converge to.
std::vector<double> dijkstra_over_checked_edges(PlanningScene& scene, std::size_t goal) {
  const CMap& m = scene.cmap();
  const GridNeighbours neighbours(m);
  std::vector<double> g(m.total(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  g[goal] = 0;
  open.push({0.0, goal});
  while (!open.empty()) {
    const auto [d, u] = open.top();
    open.pop();
    if (d > g[u]) continue;
    neighbours.for_each(u, [&](std::size_t v, float) {
      if (m.blocked(v)) return;
      const double nd = d + (m.center(v) - m.center(u)).norm();
      if (nd < g[v] && scene.checker().segment_free(m.center(u), m.center(v))) {
        g[v] = nd;
        open.push({nd, v});
      }
    });
  }
  return g;
}

// An unsmoothed grid path is start -> its snapped cell -> grid edges -> the goal's cell -> goal. Lazy edge removal
// drops only edges that fail the checker, so its length is the optimum over the checked-edge graph plus the two
// snaps: never longer (the upper bound), and never shorter than the C-map optimum, which ignores edge checks.
TEST(Planners, GridPathIsNoLongerThanDijkstraOptimumPlusSnaps) {
  int longer_than_cmap_optimum = 0;
  for (const std::uint64_t seed : {104, 111, 129}) {  // 111 and 129 have queries whose edge checks cut the path
    auto scene = test::random_scene("planar2", seed);
    std::mt19937_64 rng(seed);
    const CMap& m = scene->cmap();
    for (int k = 0; k < 4; ++k) {
      PlanRequest req;
      req.start = test::random_free_config(*scene, rng);
      req.goal = test::random_free_config(*scene, rng, req.start);
      req.options.smooth = false;
      const long g = scene->snap_to_free_cell(req.goal), s = scene->snap_to_free_cell(req.start);
      ASSERT_GE(g, 0);
      ASSERT_GE(s, 0);
      const double snaps = (req.start - m.center(static_cast<std::size_t>(s))).norm() +
                           (req.goal - m.center(static_cast<std::size_t>(g))).norm();
      const double cmap_optimum = dijkstra(m, static_cast<std::size_t>(g)).cost[static_cast<std::size_t>(s)];
      const double checked_optimum = dijkstra_over_checked_edges(*scene, static_cast<std::size_t>(g))[s];
      ASSERT_TRUE(std::isfinite(checked_optimum)) << "seed " << seed << " query " << k;
      for (const std::string planner : {"dijkstra", "astar"}) {
        req.planner = planner;
        const PlanResult r = scene->plan(req);
        ASSERT_EQ(r.status, Status::kOk) << planner << ": " << r.message;
        EXPECT_LE(r.length, checked_optimum + snaps + 1e-4) << planner << " seed " << seed << " query " << k;
        EXPECT_GE(r.length, cmap_optimum + snaps - 1e-4) << planner << " seed " << seed << " query " << k;
      }
      longer_than_cmap_optimum += checked_optimum > cmap_optimum + 1e-4;
    }
  }
  // Otherwise both bounds are the same number and the upper one says nothing new.
  EXPECT_GE(longer_than_cmap_optimum, 2) << "no query where edge checks lengthen the grid path";
}

TEST(Verification, PlantedTrajectoryThroughAnObstacleIsRejected) {
  auto scene = test::random_scene("planar2", 105);
  std::mt19937_64 rng(6);
  // Find two free configurations whose straight segment crosses a C-obstacle.
  for (int attempt = 0; attempt < 500; ++attempt) {
    const Config a = test::random_free_config(*scene, rng), b = test::random_free_config(*scene, rng);
    if (scene->checker().segment_free(a, b)) continue;
    EXPECT_EQ(scene->checker().first_invalid_segment({a, b}), 0);
    EXPECT_FALSE(scene->checker().path_free({a, b}));
    // A path that goes there and back still fails on its first segment.
    EXPECT_EQ(scene->checker().first_invalid_segment({a, a, b, a}), 1);
    return;
  }
  FAIL() << "no colliding segment found";
}

TEST(BadQueries, EachGetsItsStatus) {
  auto scene = test::random_scene("planar2", 106);
  std::mt19937_64 rng(7);
  const Config free_q = test::random_free_config(*scene, rng);
  auto plan = [&](Config start, Config goal, std::string planner = "astar") {
    PlanRequest req;
    req.start = std::move(start);
    req.goal = std::move(goal);
    req.planner = std::move(planner);
    return scene->plan(req);
  };
  EXPECT_EQ(plan((Config(3) << 0, 0, 0).finished(), free_q).status, Status::kBadRequest);
  EXPECT_EQ(plan((Config(2) << NAN, 0).finished(), free_q).status, Status::kBadRequest);
  EXPECT_EQ(plan(free_q, (Config(2) << 4.0, 0).finished()).status, Status::kOutOfLimits);
  const PlanResult unknown = plan(free_q, free_q, "teleport");
  EXPECT_EQ(unknown.status, Status::kBadRequest);
  EXPECT_NE(unknown.message.find("teleport"), std::string::npos);
  // A configuration in collision, found by sampling the exact checker.
  Config blocked;
  std::uniform_real_distribution<double> uni(-3.1, 3.1);
  for (int i = 0; i < 100000 && blocked.size() == 0; ++i) {
    Config q = (Config(2) << uni(rng), uni(rng)).finished();
    if (scene->checker().in_collision(q)) blocked = q;
  }
  ASSERT_EQ(blocked.size(), 2);
  EXPECT_EQ(plan(blocked, free_q).status, Status::kStartInCollision);
  EXPECT_EQ(plan(free_q, blocked).status, Status::kGoalInCollision);
  const PlanResult needs_model = plan(free_q, test::random_free_config(*scene, rng, free_q), "c2g");
  EXPECT_EQ(needs_model.status, Status::kBadRequest);
}

// A random planar2 scene with free cell centres in two different C-map components (the first such seed from 200).
bool disconnected_query(std::shared_ptr<PlanningScene>* scene, Config* start, Config* goal) {
  for (std::uint64_t seed = 200; seed < 260; ++seed) {
    auto s = test::random_scene("planar2", seed);
    const auto& comp = s->components();
    const CMap& m = s->cmap();
    std::size_t a = m.total(), b = m.total();
    for (std::size_t c = 0; c < m.total(); ++c) {
      if (comp[c] < 0 || s->checker().in_collision(m.center(c))) continue;
      if (a == m.total())
        a = c;
      else if (comp[c] != comp[a])
        b = c;
    }
    if (b == m.total()) continue;
    *scene = s;
    *start = m.center(a);
    *goal = m.center(b);
    return true;
  }
  return false;
}

TEST(BadQueries, DisconnectedGoalIsUnreachableAtOnce) {
  std::shared_ptr<PlanningScene> scene;
  Config start, goal;
  if (disconnected_query(&scene, &start, &goal)) {
    for (const std::string planner : {"astar", "rrtconnect"}) {
      PlanRequest req;
      req.start = start;
      req.goal = goal;
      req.planner = planner;
      req.options.timeout_s = 30;
      const PlanResult r = scene->plan(req);
      EXPECT_EQ(r.status, Status::kUnreachable) << r.message;
      EXPECT_LT(r.time_ms.at("total"), 30000.0);  // answered without burning the sampling budget
    }
    return;
  }
  GTEST_SKIP() << "no random workspace with two components among the seeds tried";
}

// A deadline already passed, on a new workspace: every planner answers timeout before its C-map is built (the
// C-map, its components, the unreachability proof and the network's encoding stop at the deadline), and the scene
// then plans normally, nothing half-built kept.
TEST(Deadline, APassedDeadlineOnANewWorkspaceIsATimeoutForEveryPlanner) {
  auto robot = test::shipped_robot("planar2");
  const auto model = LearnedModel::load(test::source_path("models/planar2"), *robot);
  std::uint64_t seed = 400;
  for (const auto& p : planner_table()) {
    // The queries come from a twin scene: picking free configurations builds the C-map of the scene they use.
    auto twin = test::random_scene("planar2", seed), scene = test::random_scene("planar2", seed);
    ++seed;
    const LearnedContext learned(scene, model);
    std::mt19937_64 rng(seed);
    PlanRequest req;
    req.start = test::random_free_config(*twin, rng);
    req.goal = test::random_free_config(*twin, rng, req.start);
    req.planner = p.name;
    req.options.stop_by = std::chrono::steady_clock::now();
    const PlanResult late = scene->plan(req, &learned);
    EXPECT_EQ(late.status, Status::kTimeout) << p.name << ": " << late.message;
    EXPECT_NE(late.message.find("C-map"), std::string::npos) << p.name << ": " << late.message;
    req.options.stop_by = std::chrono::steady_clock::time_point::max();
    const PlanResult r = scene->plan(req, &learned);
    EXPECT_TRUE(r.status == Status::kOk || r.status == Status::kUnreachable) << p.name << ": " << r.message;
  }
  // On a built C-map, start and goal in different components: the proof of unreachability stops at the deadline.
  std::shared_ptr<PlanningScene> scene;
  PlanRequest req;
  ASSERT_TRUE(disconnected_query(&scene, &req.start, &req.goal)) << "no random workspace with two components";
  req.planner = "astar";
  req.options.stop_by = std::chrono::steady_clock::now();
  const PlanResult r = scene->plan(req);
  EXPECT_EQ(r.status, Status::kTimeout) << r.message;
  EXPECT_NE(r.message.find("proving"), std::string::npos) << r.message;
}

// The trajectory of `c2g plan --json` as text: the part between "trajectory": and the next "]]".
std::string cli_trajectory(const std::string& args) {
  const std::string cmd = std::string(C2G_BIN) + " plan --local --json " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  pclose(p);
  const auto at = out.find("\"trajectory\"");
  return at == std::string::npos ? out : out.substr(at, out.find("]]", at) - at);
}

// Planner settings by name: every setting of the table is accepted at its default and its ends, an unknown one or
// one out of range is bad_request naming it, and a setting reaches its planner (RRT-Connect's path without OMPL's
// simplifier is longer than with it, on the same seed).
TEST(PlannerSettings, CheckedByNameAndRangeAndReachTheirPlanner) {
  for (const auto& p : planner_table())
    for (const auto& s : p.settings) {
      for (double v : {s.default_value, s.min, s.max})
        EXPECT_NO_THROW(check_settings(p.name, {{s.name, v}})) << p.name << " " << s.name << " = " << v;
      EXPECT_THROW(check_settings(p.name, {{s.name, s.max + 1}}), InputError) << p.name << " " << s.name;
      if (s.whole) {
        EXPECT_THROW(check_settings(p.name, {{s.name, s.min + 0.5}}), InputError) << s.name;
      }
    }
  auto robot = test::shipped_robot("planar2");
  std::vector<uint8_t> gray(256 * 256, 255);
  for (int r = 100; r < 140; ++r)
    for (int c = 200; c < 230; ++c) gray[static_cast<std::size_t>(r) * 256 + static_cast<std::size_t>(c)] = 0;
  auto scene = std::make_shared<PlanningScene>(robot, workspace_from_gray(gray, 256, 256, *robot, SourceParams()),
                                               std::make_shared<CMapTables>());
  PlanRequest req;
  req.start = Eigen::Vector2d(0.5, 0.3);
  req.goal = Eigen::Vector2d(-2.0, 1.0);
  req.planner = "astar";
  req.settings = {{"stall_steps", 3}};
  PlanResult bad = scene->plan(req);
  EXPECT_EQ(bad.status, Status::kBadRequest);
  EXPECT_NE(bad.message.find("no setting 'stall_steps'"), std::string::npos) << bad.message;
  req.settings = {{"max_lazy_rounds", 0}};
  bad = scene->plan(req);
  EXPECT_EQ(bad.status, Status::kBadRequest);
  EXPECT_NE(bad.message.find("max_lazy_rounds"), std::string::npos) << bad.message;
  req.planner = "rrtconnect";
  req.options.smooth = false;
  req.options.seed = 7;
  double length[2] = {0, 0};
  for (int simplify = 0; simplify < 2; ++simplify) {
    req.settings = {{"simplify", simplify}};
    const PlanResult r = scene->plan(req);
    ASSERT_EQ(r.status, Status::kOk) << r.message;
    length[simplify] = r.length;
  }
  EXPECT_GT(length[0], length[1] * 1.05) << "the simplifier shortens RRT-Connect's path";
}

// docs/contract.md's settings table is the code's: a row per setting with its planners, default and range.
TEST(PlannerSettings, TheContractsTableIsTheTable) {
  std::ifstream f(C2G_SOURCE_DIR "/docs/contract.md");
  std::stringstream text;
  text << f.rdbuf();
  const std::string doc = text.str();
  auto num = [](double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  };
  for (const auto& p : planner_table())
    for (const auto& s : p.settings) {
      const std::string cells = "| `" + s.name + "` | " + num(s.default_value) + " | " + num(s.min) + " - " +
                                num(s.max) + (s.whole ? ", whole" : "") + " |";
      bool found = false;
      for (std::size_t at = doc.find(cells); at != std::string::npos && !found; at = doc.find(cells, at + 1)) {
        const std::size_t row = doc.rfind('\n', at) + 1;
        found = doc.substr(row, at - row).find(p.name) != std::string::npos;
      }
      EXPECT_TRUE(found) << "docs/contract.md lacks the row of " << p.name << ": " << cells;
    }
}

TEST(Reproducible, TheSameSeedGivesTheSamePathInOneProcessAndAcrossProcesses) {
  // Three blocks in the README's 1 m image: several homotopy classes, so differently seeded searches differ.
  std::vector<uint8_t> gray(256 * 256, 255);
  auto block = [&](int r0, int r1, int c0, int c1) {
    for (int r = r0; r < r1; ++r)
      for (int c = c0; c < c1; ++c) gray[static_cast<std::size_t>(r) * 256 + static_cast<std::size_t>(c)] = 0;
  };
  block(100, 140, 200, 230);
  block(30, 60, 60, 200);
  block(160, 250, 40, 70);
  auto robot = test::shipped_robot("planar2");
  auto scene = std::make_shared<PlanningScene>(robot, workspace_from_gray(gray, 256, 256, *robot, SourceParams()),
                                               std::make_shared<CMapTables>());
  for (const char* planner : {"rrt", "rrtconnect"}) {
    PlanRequest req;
    req.start = Eigen::Vector2d(0.5, 0.3);
    req.goal = Eigen::Vector2d(-2.0, 1.0);
    req.planner = planner;
    req.options.timeout_s = 30;
    req.options.smooth = false;
    req.options.seed = 7;
    const PlanResult first = scene->plan(req), second = scene->plan(req);
    ASSERT_EQ(first.status, Status::kOk) << first.message;
    EXPECT_EQ(first.trajectory, second.trajectory) << planner;
    // Another seed explores differently: the search is really seeded (a fixed path would pass the check above).
    req.options.seed = 8;
    const PlanResult other = scene->plan(req);
    ASSERT_EQ(other.status, Status::kOk) << other.message;
    EXPECT_NE(other.trajectory, first.trajectory) << planner;
  }
  // Across processes: the CLI on an image with a block, twice.
  const std::string dir = test::temp_dir();
  std::string pgm = "P5 64 64 255\n";
  for (int r = 0; r < 64; ++r)
    for (int c = 0; c < 64; ++c) pgm += static_cast<char>(r > 20 && r < 40 && c > 40 && c < 50 ? 0 : 255);
  test::write_file(dir + "/block.pgm", pgm);
  for (const char* planner : {"rrt", "rrtconnect"}) {
    const std::string args = "--robot " + test::source_path("models/robots/planar2.yaml") + " --workspace " + dir +
                             "/block.pgm --mpp 0.015625 --start 0.5,0.3 --goal -2.0,1.0 --seed 11 --planner " + planner;
    const std::string a = cli_trajectory(args), b = cli_trajectory(args);
    ASSERT_NE(a.find("trajectory"), std::string::npos) << a;
    EXPECT_EQ(a, b) << planner;
  }
}

}  // namespace
}  // namespace c2g
