// The learned cost-to-go: the Eigen evaluator against LibTorch autograd, a tiny model that overfits one workspace
// and then plans through it, dataset determinism, refusal of corrupt or mismatched model files, the shipped models'
// quality without the A* repair (also on an OctoMap workspace), and concurrent plans on one PlanningScene.
#include <gtest/gtest.h>
#include <octomap/octomap.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "c2g/common/status.hpp"
#include "c2g/learning/dataset.hpp"
#include "c2g/learning/learned_context.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/planning/planner.hpp"
#include "c2g/robot/arm_family.hpp"
#include "c2g/robot/robot_files.hpp"
#include "c2g/training/hof_training.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "hof_torch.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

HofArchitecture tiny() {
  HofArchitecture a;
  a.hidden = 32;
  a.layers = 3;
  a.trunk = 8;
  a.branch = 8;
  a.latent = 32;
  return a;
}

TEST(Dataset, SameSeedSameSampleOtherSeedOtherSample) {
  auto robot = test::shipped_robot("planar2");
  DatasetOptions opt;
  opt.points = 64;
  const Sample a = make_sample(*robot, opt, 7, 3), b = make_sample(*robot, opt, 7, 3),
               c = make_sample(*robot, opt, 8, 3);
  EXPECT_EQ(a.cmap.cells, b.cmap.cells);
  EXPECT_EQ(a.goal, b.goal);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.label, b.label);
  EXPECT_NE(a.cmap.cells, c.cmap.cells);
  EXPECT_EQ(a.label.size(), 64u);
  for (float l : a.label) EXPECT_TRUE(std::isfinite(l) && l >= 0);
}

TEST(Evaluator, MatchesLibTorchValueAndAutogradGradient) {
  auto robot = test::shipped_robot("planar2");
  torch::manual_seed(3);
  HofSpec spec = make_hof_spec(*robot, tiny());
  HofNet net(spec);
  {
    torch::NoGradGuard ng;  // make the generated part matter
    for (auto& p : net->named_parameters())
      if (p.key().rfind("fc2", 0) == 0) p.value().mul_(20);
  }
  const std::string dir = test::temp_dir() + "/model";
  save_hof(net, dir, "");
  auto model = LearnedModel::load(dir, *robot);
  DatasetOptions opt;
  const Sample s = make_sample(*robot, opt, 1, 0);
  const Config goal = s.goal;
  auto fn = model->function(*model->encode(s.cmap), goal);

  std::vector<float> cells(s.cmap.cells.begin(), s.cmap.cells.end());
  auto cm = torch::from_blob(cells.data(), {1, 1, 64, 64}, torch::kFloat).clone();
  std::vector<float> g(goal.data(), goal.data() + 2);
  auto gn = normalise(spec, torch::from_blob(g.data(), {1, 2}, torch::kFloat).clone());
  auto w = net->weights(net->trunk_forward(cm), gn).detach();
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> uni(-3.0, 3.0);
  for (int k = 0; k < 20; ++k) {
    const Config q = (Config(2) << uni(rng), uni(rng)).finished();
    std::vector<float> qv{static_cast<float>(q[0]), static_cast<float>(q[1])};
    auto qt = torch::from_blob(qv.data(), {1, 1, 2}, torch::kFloat).clone().requires_grad_();
    auto qn = normalise(spec, qt);
    auto x = torch::cat({qn, qn - gn.unsqueeze(1)}, 2);
    auto y = net->apply_mlp(w, x) * spec.value_scale;
    y.sum().backward();
    Eigen::VectorXd grad;
    const double v = fn->value_and_gradient(q, &grad);
    EXPECT_NEAR(v, y.item<double>(), 1e-4 * (1 + std::abs(v)));
    EXPECT_NEAR(fn->value(q), v, 1e-9);
    auto tg = qt.grad().reshape({2});
    EXPECT_NEAR(grad[0], tg[0].item<double>(), 1e-3 * (1 + std::abs(grad[0])));
    EXPECT_NEAR(grad[1], tg[1].item<double>(), 1e-3 * (1 + std::abs(grad[1])));
  }
}

// Plans each query with c2g-raw and c2g on `scene`. The two share the descent, so c2g needs a repair wherever c2g-raw
// does not reach the goal (and where the descent checked repair_after_checks steps); the counts are what the repair
// would otherwise hide.
struct Query {
  Config start, goal;
};
struct LearnedQuality {
  int raw_ok = 0, c2g_ok = 0, unrepaired = 0;
};
// `n` random queries whose start and goal share a component, from a generator seeded by `seed`.
std::vector<Query> random_queries(PlanningScene& scene, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Query> out;
  for (int k = 0; k < n; ++k) {
    const Config start = test::random_free_config(scene, rng);
    out.push_back({start, test::random_free_config(scene, rng, start)});
  }
  return out;
}

LearnedQuality learned_quality(const PlanningScene& scene, const LearnedContext& learned,
                               const std::vector<Query>& queries) {
  LearnedQuality out;
  for (const Query& q : queries) {
    PlanRequest req;
    req.start = q.start;
    req.goal = q.goal;
    req.planner = "c2g-raw";
    const PlanResult raw = scene.plan(req, &learned);
    req.planner = "c2g";
    const PlanResult full = scene.plan(req, &learned);
    EXPECT_EQ(full.status, Status::kOk) << full.message;
    EXPECT_TRUE(full.verified);
    if (raw.status == Status::kOk) {
      EXPECT_TRUE(raw.verified);
      EXPECT_FALSE(raw.repaired);
      EXPECT_EQ(raw.trajectory.front(), q.start);
      EXPECT_EQ(raw.trajectory.back(), q.goal);
    }
    // c2g repairs every descent that c2g-raw does not complete, and also one that checked repair_after_checks steps.
    if (raw.status != Status::kOk) {
      EXPECT_TRUE(full.repaired) << "c2g did not repair a descent that c2g-raw failed";
    }
    out.raw_ok += raw.status == Status::kOk;
    out.c2g_ok += full.status == Status::kOk;
    out.unrepaired += full.status == Status::kOk && !full.repaired;
  }
  return out;
}

TEST(Training, TinyModelOverfitsOneWorkspaceAndPlansThroughIt) {
  TrainOptions opt;
  opt.robot_path = test::source_path("models/robots/planar2.yaml");
  opt.out_dir = test::temp_dir() + "/tiny";
  opt.steps = 400;
  opt.batch = 2;
  opt.lr = 3e-3;
  opt.generator_lr_scale = 1.0;
  opt.val_samples = 2;
  opt.threads = 1;
  opt.eval_every = 100;
  opt.checkpoint_every = 200;
  opt.overfit_one = true;
  opt.progress = false;
  opt.data.points = 512;
  opt.arch = tiny();
  opt.arch.hidden = 64;
  const TrainReport r = train_hof(opt);
  EXPECT_EQ(r.steps, 400);
  EXPECT_LT(r.final_loss, 0.2 * r.first_loss) << "the loss must fall";
  EXPECT_TRUE(std::filesystem::exists(opt.out_dir + "/loss_curves.png"));
  EXPECT_TRUE(std::filesystem::exists(opt.out_dir + "/checkpoint/net.pt"));

  auto robot = load_robot(opt.robot_path);
  Workspace ws;
  const Sample s = make_sample(*robot, opt.data, opt.seed, 0, &ws);
  auto scene = std::make_shared<PlanningScene>(robot, ws);
  const LearnedContext learned(scene, LearnedModel::load(opt.out_dir, *robot));
  std::mt19937_64 rng(9);
  const int n = 10;
  const long comp = scene->components()[static_cast<std::size_t>(scene->snap_to_free_cell(s.goal))];
  std::vector<Query> queries;
  for (int k = 0; k < n; ++k) queries.push_back({random_free_config(*scene, rng, comp), s.goal});
  const LearnedQuality q = learned_quality(*scene, learned, queries);
  std::printf("overfitted: c2g ok %d, unrepaired %d, c2g-raw ok %d of %d\n", q.c2g_ok, q.unrepaired, q.raw_ok, n);
  EXPECT_EQ(q.c2g_ok, n);  // A* repairs whatever the descent misses
  // The repair hides an untrained network: the descent alone must mostly reach the goal.
  EXPECT_GE(q.raw_ok, n / 2) << "gradient following of the overfitted cost-to-go should mostly reach the goal";
  EXPECT_GE(q.unrepaired, n / 2) << "most c2g answers should need no A* repair";

  // Resume continues from the checkpoint.
  opt.resume = true;
  opt.steps = 420;
  EXPECT_EQ(train_hof(opt).steps, 420);
}

// A model for every 2-joint arm: trained on drawn arms, it records no robot kind or limits, loads for an arm it never
// saw (other limits) and for planar2, and is refused, by name, for a 3-joint arm and for other C-map cells.
TEST(Training, AnyArmModelTrainsOnDrawnArmsAndServesOtherArms) {
  TrainOptions opt;
  opt.arm_joints = 2;
  opt.arms = 3;
  opt.out_dir = test::temp_dir() + "/any2";
  opt.steps = 6;
  opt.batch = 2;
  opt.val_samples = 2;
  opt.threads = 1;
  opt.eval_every = 3;
  opt.checkpoint_every = 6;
  opt.progress = false;
  opt.data.points = 64;
  opt.arch = tiny();
  const TrainReport r = train_hof(opt);
  EXPECT_EQ(r.steps, 6);
  EXPECT_TRUE(std::isfinite(r.val_loss));
  EXPECT_TRUE(std::filesystem::exists(opt.out_dir + "/checkpoint/arms/train-002.yaml"));
  std::ifstream in(opt.out_dir + "/model.yaml");
  const std::string yaml((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(yaml.find("robot_kind: any"), std::string::npos) << yaml;
  EXPECT_EQ(yaml.find("limits:"), std::string::npos) << "an any-arm model takes the limits of the robot it serves";

  const auto unseen = write_arms(arm_family(2, true), 77, 1, test::temp_dir() + "/unseen");
  auto arm = load_robot(unseen[0]);
  auto model = LearnedModel::load(opt.out_dir, *arm);
  EXPECT_NE(model->description().find("any 2-joint arm"), std::string::npos) << model->description();
  EXPECT_NO_THROW(LearnedModel::load(opt.out_dir, *test::shipped_robot("planar2")));
  try {
    LearnedModel::load(opt.out_dir, *test::shipped_robot("arm3"));
    FAIL() << "a 2-joint model loaded for arm3";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("2 planned joints"), std::string::npos) << e.what();
  }
  std::string text;
  {
    std::ifstream f(unseen[0]);
    text.assign(std::istreambuf_iterator<char>(f), {});
  }
  const auto pos = text.find("[64, 64]");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 8, "[32, 32]");
  test::write_file(unseen[0], text);
  try {
    LearnedModel::load(opt.out_dir, *load_robot(unseen[0]));
    FAIL() << "a model of 64 x 64 cells loaded for a 32 x 32 C-map";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("[64, 64]"), std::string::npos) << e.what();
  }
  // Fine-tuning: a run may start from a model's weights and architecture.
  TrainOptions more = opt;
  more.out_dir = test::temp_dir() + "/any2b";
  more.init_dir = opt.out_dir;
  more.arch = HofArchitecture();  // replaced by the init model's
  more.steps = 1;
  more.eval_every = 1;
  EXPECT_NO_THROW(train_hof(more));
}

TEST(ModelFiles, CorruptOrMismatchedModelsAreRefused) {
  auto planar = test::shipped_robot("planar2");
  auto arm3 = test::shipped_robot("arm3");
  const std::string dir = test::temp_dir() + "/m";
  save_hof(HofNet(make_hof_spec(*planar, tiny())), dir, "");
  EXPECT_NO_THROW(LearnedModel::load(dir, *planar));
  try {
    LearnedModel::load(dir, *arm3);
    FAIL() << "a planar model loaded for arm3";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planar"), std::string::npos) << e.what();
  }
  EXPECT_THROW(LearnedModel::load("/nonexistent/model", *planar), InputError);
  // Truncated weights.
  const auto size = std::filesystem::file_size(dir + "/weights.safetensors");
  std::filesystem::resize_file(dir + "/weights.safetensors", size / 2);
  EXPECT_THROW(LearnedModel::load(dir, *planar), InputError);
  // Garbage weights.
  test::write_file(dir + "/weights.safetensors", "definitely not a safetensors file");
  EXPECT_THROW(LearnedModel::load(dir, *planar), InputError);
  // Architecture in model.yaml that does not match the tensors.
  save_hof(HofNet(make_hof_spec(*planar, tiny())), dir, "");
  std::string yaml;
  {
    std::ifstream in(dir + "/model.yaml");
    yaml.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto pos = yaml.find("hidden: 32");
  ASSERT_NE(pos, std::string::npos);
  yaml.replace(pos, 10, "hidden: 48");
  test::write_file(dir + "/model.yaml", yaml);
  EXPECT_THROW(LearnedModel::load(dir, *planar), InputError);
}

// The shipped model of a robot, or nullptr (and a test failure) when models/<name>/ has no weights.
std::shared_ptr<LearnedModel> shipped_model(const std::string& name) {
  const std::string dir = test::source_path("models/" + name);
  if (!std::filesystem::exists(dir + "/weights.safetensors")) {
    ADD_FAILURE() << "shipped model " << dir << " is missing";
    return nullptr;
  }
  return LearnedModel::load(dir, *test::shipped_robot(name));
}

// Each shipped model plans on a random workspace: every c2g answer is ok and verified, and most of them come from
// the network alone (c2g-raw succeeds, c2g needs no repair). A model trained one step passes the first part only.
TEST(ShippedModels, LoadAndPlanWhenPresent) {
  for (const std::string name : {"planar2", "arm3"}) {
    auto model = shipped_model(name);
    if (!model) continue;
    auto scene = test::random_scene(name, 77);
    const LearnedContext learned(scene, model);
    const LearnedQuality q = learned_quality(*scene, learned, random_queries(*scene, 10, 10));
    std::printf("%s: c2g ok %d, unrepaired %d, c2g-raw ok %d of 10\n", name.c_str(), q.c2g_ok, q.unrepaired, q.raw_ok);
    EXPECT_EQ(q.c2g_ok, 10) << name;
    // The shipped models reach about 96% with c2g-raw on held-out workspaces (models/*/MODEL_CARD.md).
    EXPECT_GE(q.raw_ok, 7) << name;
    EXPECT_GE(q.unrepaired, 7) << name;
  }
}

// The goal functions of a learned context: a goal asked again gets the same function, a goal in use stays while
// thousands of others come and go, the oldest unused ones leave, and the bytes held stay within the bound.
TEST(ShippedModels, TheGoalCacheKeepsRecentGoalsWithinItsBound) {
  auto model = shipped_model("planar2");
  if (!model) return;
  auto scene = test::random_scene("planar2", 78);
  const LearnedContext learned(scene, model);
  auto goal = [](int i) {
    Config g(2);
    g << -3.0 + 6.0 * (i % 97) / 97.0, -3.0 + 6.0 * (i / 97) / 97.0;
    return g;
  };
  const auto kept = learned.function(goal(0)), early = learned.function(goal(1));
  EXPECT_EQ(learned.function(goal(0)), kept);
  const std::size_t encoding = learned.encoding(Termination())->memory_bytes();
  std::size_t most = 0;
  for (int i = 2; i < 4000; ++i) {
    learned.function(goal(i));
    if (i % 100 == 0) {
      EXPECT_EQ(learned.function(goal(0)), kept) << "a goal in use left the cache at " << i;
    }
    most = std::max(most, learned.memory_bytes());
  }
  EXPECT_EQ(learned.function(goal(0)), kept);
  EXPECT_NE(learned.function(goal(1)), early) << "the oldest unused goal is still cached after 4000 others";
  EXPECT_LE(most, encoding + LearnedContext::kGoalBytes);
  EXPECT_GT(most, encoding + LearnedContext::kGoalBytes / 2) << "the cache keeps far fewer goals than its bound";
}

// Quality guard for the shipped models and the descent's step rule: on workspaces that training never saw, plain
// gradient following (no A* repair) must reach most goals, and every path it returns is verified.
TEST(ShippedModels, GradientFollowingReachesMostGoalsOnUnseenWorkspaces) {
  for (const std::string name : {"planar2", "arm3"}) {
    auto model = shipped_model(name);
    if (!model) continue;
    int ok = 0, n = 0;
    for (std::uint64_t seed = 300; seed < 305; ++seed) {
      auto scene = test::random_scene(name, seed);
      const LearnedContext learned(scene, model);
      std::mt19937_64 rng(seed);
      for (int k = 0; k < 4; ++k, ++n) {
        PlanRequest req;
        req.start = test::random_free_config(*scene, rng);
        req.goal = test::random_free_config(*scene, rng, req.start);
        req.planner = "c2g-raw";
        const PlanResult r = scene->plan(req, &learned);
        if (r.status != Status::kOk) continue;
        EXPECT_TRUE(r.verified) << name;
        EXPECT_EQ(r.trajectory.back(), req.goal);
        ++ok;
      }
    }
    EXPECT_GE(ok, n * 8 / 10) << name << ": c2g-raw reached " << ok << " of " << n << " goals";
  }
}

// The joint-count models (models/joints-2, models/joints-3) on arms that training never saw (another stream, drawn
// from the held-out ranges, which are wider than training's in every parameter),
// found as a user's robot file finds them (no `model:` key, no model of its own): every c2g answer ok and verified,
// most of them from the network alone.
TEST(ShippedModels, JointCountModelsPlanForHeldOutArms) {
  DatasetOptions data;
  data.image_side = 128;
  for (int joints : {2, 3}) {
    const auto files =
        write_arms(arm_family(joints, true), 4242, 3, test::temp_dir() + "/held" + std::to_string(joints));
    for (const auto& f : files) {
      const std::string dir = default_model_dir(f);
      if (dir.empty()) {
        ADD_FAILURE() << "no joint-count model (joints-" << joints << ") for " << f;
        continue;
      }
      auto robot = load_robot(f);
      auto model = LearnedModel::load(dir, *robot);
      std::mt19937_64 rng(joints * 100 + 1);
      auto scene = std::make_shared<PlanningScene>(robot, random_workspace(*robot, data, rng));
      const LearnedContext learned(scene, model);
      const LearnedQuality q = learned_quality(*scene, learned, random_queries(*scene, 10, 10));
      std::printf("%s: c2g ok %d, unrepaired %d, c2g-raw ok %d of 10\n", f.c_str(), q.c2g_ok, q.unrepaired, q.raw_ok);
      EXPECT_EQ(q.c2g_ok, 10) << f;
      EXPECT_GE(q.raw_ok, 7) << f;
    }
  }
}

// The learned planner on an OctoMap workspace: boxes of the training kind (random_workspace's boxes of random heights
// on the table) resampled at 2 cm into an OcTree and written as a real .bt file, loaded like `--workspace scan.bt`.
TEST(ShippedModels, LearnedPlannerOnAnOctomapWorkspace) {
  auto model = shipped_model("arm3");
  if (!model) return;
  auto robot = test::shipped_robot("arm3");
  std::mt19937_64 rng(21);
  const Workspace boxes = random_workspace(*robot, DatasetOptions(), rng);
  constexpr double kRes = 0.02;
  octomap::OcTree tree(kRes);
  int occupied = 0;
  const Eigen::Vector3d extent = boxes.voxel.cwiseProduct(boxes.size.cast<double>());
  for (double z = kRes / 2; z < extent.z(); z += kRes) {
    for (double y = kRes / 2; y < extent.y(); y += kRes) {
      for (double x = kRes / 2; x < extent.x(); x += kRes) {
        const Eigen::Vector3d v = Eigen::Vector3d(x, y, z).cwiseQuotient(boxes.voxel);
        if (!boxes.occ(static_cast<int>(v.x()), static_cast<int>(v.y()), static_cast<int>(v.z()))) continue;
        const Eigen::Vector3d p = boxes.origin + Eigen::Vector3d(x, y, z);
        tree.updateNode(
            octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())), true);
        ++occupied;
      }
    }
  }
  ASSERT_GT(occupied, 0);
  const std::string path = test::temp_dir() + "/boxes.bt";
  ASSERT_TRUE(tree.writeBinary(path));
  WorkspaceSpec spec;
  spec.name = path;
  spec.kind = guess_workspace_kind(path);
  ASSERT_EQ(spec.kind, "octomap");
  auto scene = std::make_shared<PlanningScene>(load_workspace(read_file_bytes(path), robot, spec));
  const double free_share = scene->cmap().free_fraction();
  EXPECT_GT(free_share, 0.3);
  EXPECT_LT(free_share, 0.95) << "the boxes should block part of the C-map";
  const LearnedContext learned(scene, model);
  const LearnedQuality q = learned_quality(*scene, learned, random_queries(*scene, 10, 22));
  std::printf("arm3 on an OctoMap (%.0f%% free): c2g ok %d, unrepaired %d, c2g-raw ok %d of 10\n", 100 * free_share,
              q.c2g_ok, q.unrepaired, q.raw_ok);
  EXPECT_EQ(q.c2g_ok, 10);
  EXPECT_GE(q.raw_ok, 7);
}

// PlanningScene and LearnedContext promise that plan() may run on several threads at once. Threads start together on
// a fresh scene and context (C-map, components, encoding and the goal cache are built while they race; more goals
// than the cache keeps) and must get exactly the answers that the same queries get one after another on an identical
// scene.
TEST(PlanningSceneThreads, ConcurrentPlansMatchSequentialOnes) {
  auto model = shipped_model("planar2");
  if (!model) return;
  auto concurrent = test::random_scene("planar2", 31), sequential = test::random_scene("planar2", 31);
  const LearnedContext concurrent_learned(concurrent, model), sequential_learned(sequential, model);
  std::mt19937_64 rng(32);
  std::vector<PlanRequest> requests;
  const char* planners[] = {"c2g", "c2g-raw", "astar", "dijkstra"};
  for (int k = 0; k < 48; ++k) {
    PlanRequest req;
    req.start = test::random_free_config(*sequential, rng);
    req.goal = test::random_free_config(*sequential, rng, req.start);
    req.planner = planners[k % 4];
    requests.push_back(req);
  }
  std::vector<PlanResult> expected;
  for (const auto& req : requests) expected.push_back(sequential->plan(req, &sequential_learned));

  constexpr int kThreads = 6;
  std::vector<PlanResult> got(requests.size());
  std::atomic<int> ready{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      ++ready;
      while (ready.load() < kThreads) std::this_thread::yield();
      // Each thread walks the requests from its own offset, so that several threads ask for the same goal at once.
      for (std::size_t i = 0; i < requests.size(); ++i) {
        const std::size_t k = (i + static_cast<std::size_t>(t) * 8) % requests.size();
        if (k % kThreads != static_cast<std::size_t>(t) && i % 3 != 0) continue;
        PlanResult r = concurrent->plan(requests[k], &concurrent_learned);
        if (k % kThreads == static_cast<std::size_t>(t)) got[k] = std::move(r);
        // The server measures both between plans.
        static_cast<void>(concurrent->memory_bytes() + concurrent_learned.memory_bytes());
      }
    });
  }
  for (auto& th : threads) th.join();
  for (std::size_t k = 0; k < requests.size(); ++k) {
    EXPECT_EQ(got[k].status, expected[k].status) << k << " " << requests[k].planner << ": " << got[k].message;
    EXPECT_EQ(got[k].repaired, expected[k].repaired) << k;
    EXPECT_EQ(got[k].verified, expected[k].verified) << k;
    ASSERT_EQ(got[k].trajectory.size(), expected[k].trajectory.size()) << k << " " << requests[k].planner;
    for (std::size_t i = 0; i < got[k].trajectory.size(); ++i)
      EXPECT_EQ(got[k].trajectory[i], expected[k].trajectory[i]) << k << " waypoint " << i;
  }
  int ok = 0;
  for (const auto& r : expected) ok += r.status == Status::kOk;
  EXPECT_GE(ok, 40) << "most queries should plan, or the comparison says little";
}

}  // namespace
}  // namespace c2g
