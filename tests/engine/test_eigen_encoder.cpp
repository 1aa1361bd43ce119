// The query path's Eigen network (engine/src/learning/hof_eigen.cpp) against the LibTorch network it was trained as
// (training/src/hof_torch.cpp), on the shipped models: the same cost-to-go on random C-maps, goals and
// configurations, within 1e-4 in the network's normalised output. Also: the encoder stops at a deadline.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <random>

#include "c2g/learning/dataset.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/planning/planner.hpp"
#include "hof_torch.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

struct Shipped {
  const char* model;
  const char* robot;
};

// C-maps a model may meet: one of the training family, and two of independent random cells (dense and sparse).
std::vector<CMap> test_cmaps(const RobotModel& robot) {
  std::vector<CMap> maps{make_sample(robot, DatasetOptions{}, 4242, 0).cmap};
  std::mt19937_64 rng(17);
  for (double density : {0.5, 0.1}) {
    CMap m = maps.front();
    std::bernoulli_distribution occupied(density);
    for (auto& c : m.cells) c = occupied(rng) ? 1 : 0;
    maps.push_back(m);
  }
  return maps;
}

TEST(EigenEncoder, EqualsLibTorchOnTheShippedModels) {
  for (const Shipped s : {Shipped{"planar2", "planar2"}, Shipped{"arm3", "arm3"},
                          Shipped{"planar2-full-head", "planar2"}, Shipped{"arm3-full-head", "arm3"}}) {
    const std::string dir = test::source_path(std::string("models/") + s.model);
    auto robot = test::shipped_robot(s.robot);
    const auto eigen = LearnedModel::load(dir, *robot);
    HofNet net = load_hof(dir, *robot);
    net->eval();
    const HofSpec& spec = net->spec();
    const int d = spec.dims();
    std::mt19937_64 rng(5);
    double worst = 0, spread = 0;
    for (const CMap& cmap : test_cmaps(*robot)) {
      const auto enc = eigen->encode(cmap);
      std::vector<int64_t> shape{1, 1};
      for (int c : cmap.n) shape.push_back(c);
      std::vector<float> cells(cmap.cells.begin(), cmap.cells.end());
      torch::NoGradGuard ng;
      const auto features = net->trunk_forward(torch::from_blob(cells.data(), shape, torch::kFloat).clone());
      for (int k = 0; k < 3; ++k) {
        const Config goal = test::random_config(*robot, rng);
        const auto fn = eigen->function(*enc, goal);
        std::vector<float> g(goal.data(), goal.data() + d);
        const auto gn = normalise(spec, torch::from_blob(g.data(), {1, d}, torch::kFloat).clone());
        const auto w = net->weights(features, gn);
        for (int t = 0; t < 20; ++t) {
          const Config q = test::random_config(*robot, rng);
          std::vector<float> qv(q.data(), q.data() + d);
          const auto qn = normalise(spec, torch::from_blob(qv.data(), {1, 1, d}, torch::kFloat).clone());
          const double expected = net->apply_mlp(w, torch::cat({qn, qn - gn.unsqueeze(1)}, 2)).item<double>();
          worst = std::max(worst, std::abs(fn->value(q) / spec.value_scale - expected));
          spread = std::max(spread, std::abs(expected));
        }
      }
    }
    std::printf("%s: max |Eigen - LibTorch| = %.2e (normalised output up to %.2f)\n", s.model, worst, spread);
    EXPECT_LE(worst, 1e-4) << s.model;
    EXPECT_GT(spread, 0.1) << s.model << ": the comparison is not of two near-zero functions";
  }
}

TEST(EigenEncoder, StopsAtTheDeadlineBetweenLayers) {
  auto robot = test::shipped_robot("arm3");
  const auto model = LearnedModel::load(test::source_path("models/arm3"), *robot);
  const CMap cmap = make_sample(*robot, DatasetOptions{}, 4242, 0).cmap;
  PlanOptions past;
  past.stop_by = std::chrono::steady_clock::now();
  EXPECT_EQ(model->encode(cmap, Termination(past)), nullptr) << "a deadline already passed gives no encoding";
  EXPECT_NE(model->encode(cmap, Termination()), nullptr);
}

}  // namespace
}  // namespace c2g
