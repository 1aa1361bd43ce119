// The learned cost-to-go: the Eigen evaluator against LibTorch autograd, a tiny model that overfits one workspace
// and then plans through it, dataset determinism, and refusal of corrupt or mismatched model files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "c2g/common/status.hpp"
#include "c2g/learning/dataset.hpp"
#include "c2g/learning/hof_training.hpp"
#include "c2g/learning/learned_model.hpp"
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
  Eigen::MatrixXd batch(2, 20);
  for (int k = 0; k < 20; ++k) {
    const Config q = (Config(2) << uni(rng), uni(rng)).finished();
    batch.col(k) = q;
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
  const Eigen::VectorXf vals = fn->values(batch);
  for (int k = 0; k < 20; ++k) EXPECT_NEAR(vals[k], fn->value(batch.col(k)), 1e-4 * (1 + std::abs(vals[k])));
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
  scene->set_model(LearnedModel::load(opt.out_dir, *robot));
  std::mt19937_64 rng(9);
  int raw_ok = 0, repaired_ok = 0;
  const int n = 10;
  const long comp = scene->components()[static_cast<std::size_t>(scene->snap_to_free_cell(s.goal))];
  for (int k = 0; k < n; ++k) {
    PlanRequest req;
    req.start = random_free_config(*scene, rng, comp);
    req.goal = s.goal;
    req.planner = "c2g-raw";
    raw_ok += scene->plan(req).status == Status::kOk;
    req.planner = "c2g";
    const PlanResult full = scene->plan(req);
    EXPECT_EQ(full.status, Status::kOk) << full.message;
    EXPECT_TRUE(full.verified);
    repaired_ok += full.status == Status::kOk;
  }
  EXPECT_EQ(repaired_ok, n);
  EXPECT_GE(raw_ok, n / 2) << "gradient following of the overfitted cost-to-go should mostly reach the goal";

  // Resume continues from the checkpoint.
  opt.resume = true;
  opt.steps = 420;
  EXPECT_EQ(train_hof(opt).steps, 420);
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
  const auto size = std::filesystem::file_size(dir + "/weights.pt");
  std::filesystem::resize_file(dir + "/weights.pt", size / 2);
  EXPECT_THROW(LearnedModel::load(dir, *planar), InputError);
  // Garbage weights.
  test::write_file(dir + "/weights.pt", "definitely not a torch archive");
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
  if (!std::filesystem::exists(dir + "/weights.pt")) {
    ADD_FAILURE() << "shipped model " << dir << " is missing";
    return nullptr;
  }
  return LearnedModel::load(dir, *test::shipped_robot(name));
}

TEST(ShippedModels, LoadAndPlanWhenPresent) {
  for (const std::string name : {"planar2", "arm3"}) {
    auto model = shipped_model(name);
    if (!model) continue;
    auto scene = test::random_scene(name, 77);
    scene->set_model(model);
    std::mt19937_64 rng(10);
    for (int k = 0; k < 3; ++k) {
      PlanRequest req;
      req.start = test::random_free_config(*scene, rng);
      req.goal = test::random_free_config(*scene, rng, req.start);
      req.planner = "c2g";
      const PlanResult r = scene->plan(req);
      EXPECT_EQ(r.status, Status::kOk) << name << ": " << r.message;
      EXPECT_TRUE(r.verified);
    }
  }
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
      scene->set_model(model);
      std::mt19937_64 rng(seed);
      for (int k = 0; k < 4; ++k, ++n) {
        PlanRequest req;
        req.start = test::random_free_config(*scene, rng);
        req.goal = test::random_free_config(*scene, rng, req.start);
        req.planner = "c2g-raw";
        const PlanResult r = scene->plan(req);
        if (r.status != Status::kOk) continue;
        EXPECT_TRUE(r.verified) << name;
        EXPECT_EQ(r.trajectory.back(), req.goal);
        ++ok;
      }
    }
    EXPECT_GE(ok, n * 8 / 10) << name << ": c2g-raw reached " << ok << " of " << n << " goals";
  }
}

}  // namespace
}  // namespace c2g
