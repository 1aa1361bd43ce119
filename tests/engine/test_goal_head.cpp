// The goal heads on the query path: the first_layer head's Eigen function equals LibTorch's generated MLP, and the
// batched goal heads (one matrix product for many goals) equal one call per goal, for both head kinds.
#include <gtest/gtest.h>

#include <random>

#include "c2g/learning/dataset.hpp"
#include "c2g/training/hof_training.hpp"
#include "c2g/learning/learned_model.hpp"
#include "hof_torch.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

HofArchitecture small(const std::string& head) {
  HofArchitecture a;
  a.hidden = 32;
  a.trunk = 8;
  a.branch = 8;
  a.latent = 16;
  a.goal_head = head;
  a.goal_hidden = 16;
  return a;
}

// A randomly initialised model with its generators scaled up (so that the goal and workspace matter), saved and
// loaded the way the shipped models are.
std::shared_ptr<LearnedModel> saved_model(const RobotModel& robot, const std::string& head, HofNet* net_out) {
  torch::manual_seed(11);
  HofNet net(make_hof_spec(robot, small(head)));
  {
    torch::NoGradGuard ng;
    for (auto& p : net->named_parameters())
      if (p.key().rfind("fc2", 0) == 0) p.value().mul_(20);
  }
  const std::string dir = test::temp_dir() + "/" + head;
  save_hof(net, dir, "");
  *net_out = net;
  return LearnedModel::load(dir, robot);
}

TEST(GoalHead, FirstLayerHeadMatchesLibTorch) {
  auto robot = test::shipped_robot("planar2");
  HofNet net(nullptr);
  auto model = saved_model(*robot, "first_layer", &net);
  const Sample s = make_sample(*robot, DatasetOptions{}, 1, 0);
  auto fn = model->function(*model->encode(s.cmap), s.goal);

  const auto& spec = net->spec();
  std::vector<float> cells(s.cmap.cells.begin(), s.cmap.cells.end());
  auto cm = torch::from_blob(cells.data(), {1, 1, 64, 64}, torch::kFloat).clone();
  std::vector<float> g(s.goal.data(), s.goal.data() + 2);
  auto gn = normalise(spec, torch::from_blob(g.data(), {1, 2}, torch::kFloat).clone());
  torch::NoGradGuard ng;
  auto w = net->weights(net->trunk_forward(cm), gn);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(-3.0, 3.0);
  double spread = 0;
  for (int k = 0; k < 20; ++k) {
    const Config q = (Config(2) << uni(rng), uni(rng)).finished();
    std::vector<float> qv{static_cast<float>(q[0]), static_cast<float>(q[1])};
    auto qn = normalise(spec, torch::from_blob(qv.data(), {1, 1, 2}, torch::kFloat).clone());
    const double expected =
        (net->apply_mlp(w, torch::cat({qn, qn - gn.unsqueeze(1)}, 2)) * spec.value_scale).item<double>();
    EXPECT_NEAR(fn->value(q), expected, 1e-4 * (1 + std::abs(expected)));
    spread = std::max(spread, std::abs(expected));
  }
  EXPECT_GT(spread, 1e-3);  // the comparison is not of two zero functions
}

void expect_batched_equals_single(const std::string& head) {
  auto robot = test::shipped_robot("planar2");
  HofNet net(nullptr);
  auto model = saved_model(*robot, head, &net);
  const Sample s = make_sample(*robot, DatasetOptions{}, 2, 0);
  auto enc = model->encode(s.cmap);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> uni(-3.0, 3.0);
  std::vector<Config> goals;
  for (int k = 0; k < 7; ++k) goals.push_back((Config(2) << uni(rng), uni(rng)).finished());
  const auto batch = model->functions(*enc, goals);
  ASSERT_EQ(batch.size(), goals.size());
  double differ = 0;
  for (std::size_t k = 0; k < goals.size(); ++k) {
    const auto single = model->function(*enc, goals[k]);
    EXPECT_EQ(batch[k]->goal(), goals[k]);
    for (int t = 0; t < 10; ++t) {
      const Config q = (Config(2) << uni(rng), uni(rng)).finished();
      Eigen::VectorXd gb, gs;
      const double vb = batch[k]->value_and_gradient(q, &gb), vs = single->value_and_gradient(q, &gs);
      EXPECT_NEAR(vb, vs, 1e-4 * (1 + std::abs(vs)));
      EXPECT_NEAR((gb - gs).norm(), 0.0, 1e-3 * (1 + gs.norm()));
      differ = std::max(differ, std::abs(vs - model->function(*enc, goals[(k + 1) % goals.size()])->value(q)));
    }
  }
  EXPECT_GT(differ, 1e-4);  // different goals give different functions
}

TEST(GoalHead, BatchedFirstLayerHeadsEqualSingleOnes) { expect_batched_equals_single("first_layer"); }
TEST(GoalHead, BatchedFullHeadsEqualSingleOnes) { expect_batched_equals_single("full"); }

}  // namespace
}  // namespace c2g
