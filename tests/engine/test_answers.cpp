// Right answers at the edges of the grid: `unreachable` only when proven, a passage narrower than a C-map cell found
// by the continuous fallback, the learned planner's fallback where the grid repair fails, the scene's own
// verification catching a colliding planner path, and a deadline that every planner honours.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <random>

#include "c2g/learning/learned_context.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/planning/planners.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "reference_check.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

// A 1 m planar2 picture (256 px, row 0 at the top) with the given boxes {col, row, width, height} in pixels.
std::shared_ptr<PlanningScene> planar_scene(const std::vector<std::array<int, 4>>& boxes) {
  const int side = 256;
  std::vector<uint8_t> img(side * side, 255);
  for (const auto& b : boxes)
    for (int r = b[1]; r < std::min(side, b[1] + b[3]); ++r)
      for (int c = b[0]; c < std::min(side, b[0] + b[2]); ++c) img[static_cast<std::size_t>(r) * side + c] = 0;
  auto robot = test::shipped_robot("planar2");
  return std::make_shared<PlanningScene>(robot, workspace_from_gray(img, side, side, *robot, SourceParams{}, "boxes"));
}

PlanRequest request(const Config& s, const Config& g, const std::string& planner, double timeout = 5) {
  PlanRequest r;
  r.start = s;
  r.goal = g;
  r.planner = planner;
  r.options.timeout_s = timeout;
  return r;
}

Config q2(double a, double b) { return (Config(2) << a, b).finished(); }

TEST(Unreachable, NarrowPassageBetweenCentreComponentsPlansOk) {
  // Six boxes (found by a seeded search over random boxes): start and goal lie in different components of the
  // centre-state C-map, but the proof of disconnection fails and a continuous path exists.
  auto scene = planar_scene(
      {{12, 103, 10, 7}, {159, 156, 6, 42}, {74, 185, 7, 21}, {220, 95, 44, 44}, {103, 213, 32, 7}, {98, 235, 12, 14}});
  const Config s = q2(-3.034750, -2.173562), g = q2(-1.243959, -0.266837);
  const long cs = scene->snap_to_free_cell(s), cg = scene->snap_to_free_cell(g);
  ASSERT_GE(cs, 0);
  ASSERT_GE(cg, 0);
  ASSERT_NE(scene->components()[static_cast<std::size_t>(cs)], scene->components()[static_cast<std::size_t>(cg)])
      << "the case must be split in the centre-state C-map";
  for (const char* planner : {"astar", "rrtconnect", "dijkstra"}) {
    const PlanResult r = scene->plan(request(s, g, planner));
    EXPECT_EQ(r.status, Status::kOk) << planner << ": " << r.message;
    EXPECT_TRUE(r.verified);
    EXPECT_TRUE(test::ReferenceCheck(scene->robot_ptr(), scene->workspace()).path_free(r.trajectory));
    EXPECT_NE(r.message.find("not proven unreachable"), std::string::npos) << r.message;
  }
}

TEST(Unreachable, WallAcrossTheReachIsProvenAtOnce) {
  // A 6 cm wall along +x from 5 cm off the base to beyond the reach: link 1 cannot cross q0 = 0.
  auto scene = planar_scene({{128 + 13, 128 - 8, 128, 16}});
  const Config s = q2(1.5, 0.3), g = q2(-1.5, -0.3);
  for (const char* planner : {"astar", "rrtconnect", "c2g-raw"}) {
    const PlanResult r = scene->plan(request(s, g, planner));
    EXPECT_EQ(r.status, Status::kUnreachable) << planner << ": " << r.message;
    EXPECT_NE(r.message.find("proven"), std::string::npos);
    EXPECT_EQ(r.time_ms.count("plan"), 0u) << "no planner runs on a proven split";
  }
  // The same wall cut short of link 1's reach leaves a way round: not unreachable.
  auto open = planar_scene({{128 + 13 + 80, 128 - 8, 48, 16}});
  const PlanResult r = open->plan(request(s, g, "astar"));
  EXPECT_EQ(r.status, Status::kOk) << r.message;
}

// Returns the straight segment start -> goal without checking it.
class StraightLine : public Planner {
 public:
  StraightLine() : Planner("straight") {}
  PlanResult plan(const PlanningScene&, const PlanQuery& q) override {
    PlanResult r;
    r.status = Status::kOk;
    r.trajectory = {q.start, q.goal};
    return r;
  }
};

TEST(Verification, SceneRejectsACollidingPlannerPath) {
  auto scene = planar_scene({{205, 0, 13, 256}});  // a wall at x = 0.80 m .. 0.85 m, beyond link 1
  StraightLine planner;
  // Link 2 sweeps through the wall between these two free configurations.
  const Config s = q2(0.0, 1.7), g = q2(0.0, -1.7);
  ASSERT_FALSE(scene->checker().in_collision(s));
  ASSERT_FALSE(scene->checker().in_collision(g));
  ASSERT_FALSE(scene->checker().segment_free(s, g));
  const PlanResult r = scene->plan_with(planner, request(s, g, "ignored"));
  EXPECT_EQ(r.status, Status::kNoSolution);
  EXPECT_FALSE(r.verified);
  EXPECT_NE(r.message.find("verification"), std::string::npos) << r.message;
  // A free straight motion passes the same branch.
  const PlanResult ok = scene->plan_with(planner, request(q2(2.0, 0.5), q2(2.2, 0.4), "ignored"));
  EXPECT_EQ(ok.status, Status::kOk) << ok.message;
  EXPECT_TRUE(ok.verified);
}

TEST(LearnedFallback, RrtConnectAnswersWhereDescentAndRepairFail) {
  auto scene = test::random_scene("planar2", 5000001);
  const LearnedContext learned(scene, LearnedModel::load(test::source_path("models/planar2"), scene->robot()));
  std::mt19937_64 rng(7);
  const Config s = test::random_free_config(*scene, rng);
  const Config g = test::random_free_config(*scene, rng, s);
  C2GSettings broken;
  broken.budget_tours = 0;            // the descent stops at once
  broken.repair.max_lazy_rounds = 0;  // and the grid repair gives up
  auto planner = make_c2g_planner("c2g", &learned, true, broken);
  const PlanResult r = scene->plan_with(*planner, request(s, g, "c2g"));
  ASSERT_EQ(r.status, Status::kOk) << r.message;
  EXPECT_TRUE(r.verified);
  EXPECT_TRUE(r.repaired);
  EXPECT_NE(r.message.find("RRT-Connect"), std::string::npos);
  EXPECT_TRUE(test::ReferenceCheck(scene->robot_ptr(), scene->workspace()).path_free(r.trajectory));
  broken.sampling_fallback = false;
  const PlanResult none = scene->plan_with(*make_c2g_planner("c2g", &learned, true, broken), request(s, g, "c2g"));
  EXPECT_EQ(none.status, Status::kNoSolution) << none.message;
}

// repair_after_checks: a descent that has checked that many candidate steps goes to the A* repair in c2g, and runs
// to its end in c2g-raw. On bent queries (the straight motion collides) a budget of one check hands every descent
// that is not over at once to the repair, whose path the reference verifies.
TEST(LearnedRepair, AfterTheCheckBudgetTheRepairTakesOverInC2gOnly) {
  auto scene = test::random_scene("planar2", 5000001);
  const LearnedContext learned(scene, LearnedModel::load(test::source_path("models/planar2"), scene->robot()));
  const test::ReferenceCheck reference(scene->robot_ptr(), scene->workspace());
  std::mt19937_64 rng(11);
  C2GSettings tight;
  tight.repair_after_checks = 1;
  auto c2g = make_c2g_planner("c2g", &learned, true, tight);
  auto raw = make_c2g_planner("c2g-raw", &learned, false, tight);
  C2GSettings none;
  none.repair_after_checks = 0;
  auto unbounded = make_c2g_planner("c2g", &learned, true, none);
  int bent = 0, repaired = 0, raw_reached = 0, unbounded_repaired = 0;
  for (int k = 0; k < 600 && bent < 12; ++k) {
    const Config s = test::random_free_config(*scene, rng);
    const Config g = test::random_free_config(*scene, rng, s);
    if (scene->checker().segment_free(s, g)) continue;
    ++bent;
    const PlanResult r = scene->plan_with(*c2g, request(s, g, "c2g"));
    ASSERT_EQ(r.status, Status::kOk) << r.message;
    EXPECT_TRUE(reference.path_free(r.trajectory));
    repaired += r.repaired;
    const PlanResult rr = scene->plan_with(*raw, request(s, g, "c2g-raw"));
    raw_reached += rr.status == Status::kOk;
    unbounded_repaired += scene->plan_with(*unbounded, request(s, g, "c2g")).repaired;
  }
  ASSERT_EQ(bent, 12);
  EXPECT_GE(repaired, 11);           // nearly every bent descent checks more than one step
  EXPECT_GE(raw_reached, 9);         // c2g-raw ignores the budget: its descents still reach the goal
  EXPECT_LE(unbounded_repaired, 3);  // and so does c2g without one
}

// c2g's first try, the lazy descent, tests its steps on the C-map only (a free cell's centre is free, not all of it).
// On bent queries (the straight motion collides) of unseen workspaces: every path c2g serves is free by the reference,
// many are the lazy descent's (no "lazy" phase: it was served after its certificate), and where the lazy one was not
// served the certified descent went on (as many answers as without the lazy descent).
TEST(LazyDescent, ServesOnlyCertifiedPathsAndGoesOnCertifiedWhereTheyFail) {
  for (const std::string name : {"planar2", "arm3"}) {
    const int queries = name == "planar2" ? 24 : 12;  // the reference checks take most of the time
    auto scene = test::random_scene(name, name == "planar2" ? 5000001 : 5000002);
    const LearnedContext learned(scene, LearnedModel::load(test::source_path("models/" + name), scene->robot()));
    const test::ReferenceCheck reference(scene->robot_ptr(), scene->workspace());
    C2GSettings certified_only;
    certified_only.lazy_descent = false;
    auto lazy = make_c2g_planner("c2g", &learned, true, C2GSettings{});
    auto certified = make_c2g_planner("c2g", &learned, true, certified_only);
    std::mt19937_64 rng(13);
    int bent = 0, ok_lazy = 0, ok_certified = 0, served_lazily = 0;
    for (int k = 0; k < 3000 && bent < queries; ++k) {
      const Config s = test::random_free_config(*scene, rng);
      const Config g = test::random_free_config(*scene, rng, s);
      if (scene->checker().segment_free(s, g)) continue;
      ++bent;
      const PlanResult r = scene->plan_with(*lazy, request(s, g, "c2g"));
      if (r.status == Status::kOk) {
        ++ok_lazy;
        served_lazily += r.time_ms.count("lazy") == 0;
        EXPECT_TRUE(r.verified);
        EXPECT_TRUE(reference.path_free(r.trajectory)) << name << ": " << s.transpose() << " -> " << g.transpose();
      }
      ok_certified += scene->plan_with(*certified, request(s, g, "c2g")).status == Status::kOk;
    }
    ASSERT_EQ(bent, queries) << name;
    EXPECT_GE(ok_lazy, ok_certified) << name;
    EXPECT_GE(served_lazily, bent / 3) << name << ": the lazy descent is rarely served";
    EXPECT_LT(served_lazily, ok_lazy) << name << ": no lazy descent was refused; the certificate decided nothing here";
  }
}

TEST(Deadline, EveryPlannerStopsWithTimeout) {
  // A large arm3 workspace and far-apart queries; a deadline of a microsecond passes before any planner finishes.
  auto scene = test::random_scene("arm3", 5000002);
  const LearnedContext learned(scene, LearnedModel::load(test::source_path("models/arm3"), scene->robot()));
  scene->cmap();
  std::mt19937_64 rng(3);
  Config s, g;
  for (int k = 0; k < 50; ++k) {
    s = test::random_free_config(*scene, rng);
    g = test::random_free_config(*scene, rng, s);
    if ((s - g).norm() > 2.5) break;
  }
  for (const auto& name : planner_names()) {
    const PlanResult r = scene->plan(request(s, g, name, 1e-6), &learned);
    EXPECT_EQ(r.status, Status::kTimeout) << name << ": " << to_string(r.status) << " " << r.message;
  }
  // A raised cancel flag stops them the same way.
  std::atomic<bool> cancel{true};
  PlanRequest req = request(s, g, "rrtconnect", 30);
  req.options.cancel = &cancel;
  EXPECT_EQ(scene->plan(req).status, Status::kTimeout);
  // So does a shared absolute stop that has passed (a service request's budget), whatever timeout_s says.
  for (const auto& name : planner_names()) {
    req = request(s, g, name, 30);
    req.options.stop_by = std::chrono::steady_clock::now();
    const PlanResult r = scene->plan(req, &learned);
    EXPECT_EQ(r.status, Status::kTimeout) << name << ": " << to_string(r.status) << " " << r.message;
  }
}

// A call stops at the earlier of its own timeout_s and the shared stop_by.
TEST(Deadline, TerminationTakesTheEarlierOfTimeoutAndStopBy) {
  PlanOptions o;
  o.timeout_s = 100;
  o.stop_by = std::chrono::steady_clock::now() + std::chrono::seconds(1000);
  EXPECT_GT(Termination(o).seconds_left(), 99.0);
  EXPECT_LE(Termination(o).seconds_left(), 100.0);
  o.stop_by = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  EXPECT_LE(Termination(o).seconds_left(), 10.0);
  EXPECT_GT(Termination(o).seconds_left(), 5.0);
  o.timeout_s = 0;  // no own budget: stop_by alone
  EXPECT_LE(Termination(o).seconds_left(), 10.0);
  EXPECT_FALSE(Termination(o)());
  o.stop_by = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  EXPECT_TRUE(Termination(o)());
  EXPECT_EQ(Termination(o).seconds_left(), 0.0);
}

}  // namespace
}  // namespace c2g
