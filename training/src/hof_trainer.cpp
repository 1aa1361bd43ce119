// Training loop of the c2g-HOF network (training TU 2 of 2). Samples are generated on a producer thread while
// the network trains; validation uses held-out seeds; checkpoints allow resuming.
#include <torch/torch.h>

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/common/progress.hpp"
#include "c2g/common/status.hpp"
#include "c2g/common/timer.hpp"
#include "c2g/render/plot.hpp"
#include "c2g/robot/arm_family.hpp"
#include "c2g/training/hof_training.hpp"
#include "hof_torch.hpp"

namespace c2g {

namespace {

struct Batch {
  torch::Tensor cmaps, goals, x, y;
};

// Each sample is normalised by its own C-map's joint limits and value scale (an any-arm model's samples come from
// arms of different ranges).
Batch make_batch(const HofSpec& spec, const std::vector<Sample>& samples, int points) {
  const int d = spec.dims();
  const int64_t b = static_cast<int64_t>(samples.size());
  std::vector<int64_t> shape{b, 1};
  for (int c : spec.cells) shape.push_back(c);
  const int64_t cells = samples[0].cmap.cells.size();
  auto cm = torch::empty(shape, torch::kFloat);
  auto gn = torch::empty({b, d}, torch::kFloat);
  auto qn = torch::empty({b, points, d}, torch::kFloat);
  auto y = torch::empty({b, points}, torch::kFloat);
  for (int64_t i = 0; i < b; ++i) {
    const Sample& s = samples[static_cast<std::size_t>(i)];
    float* c = cm.data_ptr<float>() + i * cells;
    for (int64_t k = 0; k < cells; ++k) c[k] = s.cmap.cells[static_cast<std::size_t>(k)];
    const auto& lim = s.cmap.limits;
    auto norm = [&](int j, double v) {
      const auto& l = lim[static_cast<std::size_t>(j)];
      return static_cast<float>(2 * (v - l.min) / (l.max - l.min) - 1);
    };
    const float scale = hof_value_scale(lim);
    for (int j = 0; j < d; ++j) gn[i][j] = norm(j, s.goal[j]);
    const int have = static_cast<int>(s.label.size());
    float* qp = qn.data_ptr<float>() + i * points * d;
    float* yp = y.data_ptr<float>() + i * points;
    for (int p = 0; p < points; ++p) {
      const int src = have ? p % have : 0;  // short samples repeat their points
      for (int j = 0; j < d; ++j) qp[p * d + j] = have ? norm(j, s.q[static_cast<std::size_t>(src * d + j)]) : 0.0f;
      yp[p] = have ? s.label[static_cast<std::size_t>(src)] / scale : 0.0f;
    }
  }
  auto x = torch::cat({qn, qn - gn.unsqueeze(1)}, 2);
  return {cm, gn, x, y};
}

torch::Tensor batch_loss(HofNet& net, const Batch& b) {
  auto w = net->weights(net->trunk_forward(b.cmaps), b.goals);
  return torch::mse_loss(net->apply_mlp(w, b.x), b.y);
}

// Bounded queue fed by one producer thread.
class SampleStream {
 public:
  SampleStream(const std::vector<std::shared_ptr<RobotModel>>& robots, const TrainOptions& opt, int first_step,
               CMapTables* tables)
      : robots_(robots), opt_(opt), tables_(tables), next_step_(first_step), worker_([this] { run(); }) {}
  ~SampleStream() {
    {
      std::lock_guard<std::mutex> l(mu_);
      stop_ = true;
    }
    cv_.notify_all();
    worker_.join();
  }
  std::vector<Sample> pop() {
    std::unique_lock<std::mutex> l(mu_);
    cv_.wait(l, [&] { return !queue_.empty(); });
    auto s = std::move(queue_.front());
    queue_.pop_front();
    cv_.notify_all();
    return s;
  }

 private:
  void run() {
    for (;;) {
      std::vector<Sample> batch;
      const int step = next_step_++;
      for (int i = 0; i < opt_.batch; ++i) {
        const std::uint64_t index = opt_.overfit_one ? 0 : static_cast<std::uint64_t>(step) * opt_.batch + i;
        batch.push_back(make_sample(*robots_[index % robots_.size()], opt_.data, opt_.seed, index, nullptr, tables_));
      }
      std::unique_lock<std::mutex> l(mu_);
      cv_.wait(l, [&] { return stop_ || queue_.size() < 4; });
      if (stop_) return;
      queue_.push_back(std::move(batch));
      cv_.notify_all();
    }
  }
  const std::vector<std::shared_ptr<RobotModel>>& robots_;
  TrainOptions opt_;
  CMapTables* tables_;
  int next_step_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::vector<Sample>> queue_;
  bool stop_ = false;
  std::thread worker_;
};

void write_curves(const std::string& dir, const TrainReport& r) {
  std::ofstream csv(dir + "/losses.csv");
  csv << "step,split,loss\n";
  Series train{"train", {}, {}}, val{"validation (held-out)", {}, {}};
  for (const auto& [s, l] : r.train_curve) {
    csv << s << ",train," << l << "\n";
    train.x.push_back(s);
    train.y.push_back(l);
  }
  for (const auto& [s, l] : r.val_curve) {
    csv << s << ",val," << l << "\n";
    val.x.push_back(s);
    val.y.push_back(l);
  }
  write_line_plot(dir + "/loss_curves.png", "c2g-HOF training: MSE of normalised cost-to-go", {train, val}, true);
}

}  // namespace

TrainReport train_hof(const TrainOptions& opt) {
  if (opt.out_dir.empty()) throw InputError("train: --out DIR is required");
  if (opt.robot_path.empty() && opt.arm_joints <= 0) throw InputError("train: give a robot, or arm joints (2 or 3)");
  // The robots samples are drawn on: the one robot, or the drawn arms (written beside the checkpoint, so that a
  // resumed run and a reader of the model card see the same files).
  std::vector<std::shared_ptr<RobotModel>> robots, val_robots;
  auto load_all = [](const std::vector<std::string>& files, std::vector<std::shared_ptr<RobotModel>>* out) {
    for (const auto& f : files) out->push_back(load_robot(f));
  };
  if (opt.arm_joints > 0) {
    if (opt.arms < 1) throw InputError("train: arms must be at least 1");
    const std::string dir = opt.out_dir + "/checkpoint/arms";
    load_all(write_arms(arm_family(opt.arm_joints, false), opt.seed, opt.arms, dir, "train"), &robots);
    load_all(write_arms(arm_family(opt.arm_joints, false), opt.val_seed, 16, dir, "val"), &val_robots);
  } else {
    robots.push_back(load_robot(opt.robot_path));
    val_robots = robots;
  }
  torch::set_num_threads(std::max(1, opt.threads));
  torch::manual_seed(opt.seed);
  const HofArchitecture arch = opt.init_dir.empty() ? opt.arch : read_hof_architecture(opt.init_dir);
  const HofSpec spec = make_hof_spec(*robots[0], arch, opt.arm_joints > 0);
  HofNet net(spec);
  if (!opt.init_dir.empty()) load_weights(net, opt.init_dir);
  // The weight generator (fc2) fans out to every weight of the c2g MLP: at the trunk's learning rate its updates
  // swamp the generated weights with noise, so it trains with a smaller rate (measured: validation loss stalls
  // at the level of a goal-distance function otherwise).
  std::vector<torch::Tensor> generator, rest;
  for (const auto& p : net->named_parameters()) (p.key().rfind("fc2", 0) == 0 ? generator : rest).push_back(p.value());
  std::vector<torch::optim::OptimizerParamGroup> groups;
  groups.emplace_back(rest, std::make_unique<torch::optim::AdamOptions>(opt.lr));
  groups.emplace_back(generator, std::make_unique<torch::optim::AdamOptions>(opt.lr * opt.generator_lr_scale));
  torch::optim::Adam adam(groups, torch::optim::AdamOptions(opt.lr));
  std::filesystem::create_directories(opt.out_dir);
  const std::string ckpt = opt.out_dir + "/checkpoint";
  TrainReport report;
  int start = 0;
  if (opt.resume && std::filesystem::exists(ckpt + "/state.txt")) {
    torch::load(net, ckpt + "/net.pt");
    try {
      torch::load(adam, ckpt + "/adam.pt");
    } catch (const c10::Error&) {
      // A checkpoint from a run with other optimiser groups: keep the weights, start the moments afresh.
      std::fprintf(stderr, "train: optimiser state in %s does not fit; continuing with fresh Adam moments\n",
                   ckpt.c_str());
    }
    std::ifstream st(ckpt + "/state.txt");
    st >> start;
    int s;
    char split;
    double l;
    while (st >> split >> s >> l) (split == 't' ? report.train_curve : report.val_curve).push_back({s, l});
  }
  // Held-out validation batch (seed never used for training).
  // Every sample shares one grid geometry: one C-map table per robot, all kept in memory.
  CMapTables tables(std::size_t(16) << 30, robots.size() + val_robots.size());
  std::vector<Sample> val_samples;
  for (int i = 0; i < opt.val_samples; ++i) {
    const auto index = static_cast<std::uint64_t>(i);
    val_samples.push_back(
        make_sample(*val_robots[index % val_robots.size()], opt.data, opt.val_seed, index, nullptr, &tables));
  }
  const Batch val = make_batch(spec, val_samples, opt.data.points);
  auto validate = [&] {
    torch::NoGradGuard ng;
    net->eval();
    const double l = batch_loss(net, val).item<double>();
    net->train();
    return l;
  };
  auto save_checkpoint = [&](int step) {
    std::filesystem::create_directories(ckpt);
    torch::save(net, ckpt + "/net.pt");
    torch::save(adam, ckpt + "/adam.pt");
    std::ofstream st(ckpt + "/state.txt");
    st << step << "\n";
    for (const auto& [s, l] : report.train_curve) st << "t " << s << " " << l << "\n";
    for (const auto& [s, l] : report.val_curve) st << "v " << s << " " << l << "\n";
  };

  SampleStream stream(robots, opt, start, &tables);
  Timer timer;
  Progress bar("train " + spec.robot_kind, static_cast<std::size_t>(opt.steps), opt.progress);
  double running = 0, wait_ms = 0, compute_ms = 0;  // where the time goes: waiting for data vs the network
  int since = 0, step = start;
  for (; step < opt.steps; ++step) {
    // Progress through the schedule: by steps, or by time when a time limit would end the run first.
    double frac = static_cast<double>(step) / opt.steps;
    if (opt.time_limit_min > 0) frac = std::max(frac, timer.ms() / (opt.time_limit_min * 60000.0));
    frac = std::min(frac, 1.0);
    const double lr = opt.lr * (0.05 + 0.95 * 0.5 * (1 + std::cos(M_PI * frac)));  // cosine decay to 5%
    for (std::size_t g = 0; g < adam.param_groups().size(); ++g)
      static_cast<torch::optim::AdamOptions&>(adam.param_groups()[g].options())
          .lr(g == 1 ? lr * opt.generator_lr_scale : lr);
    Timer phase;
    const Batch b = make_batch(spec, stream.pop(), opt.data.points);
    wait_ms += phase.ms();
    phase.reset();
    adam.zero_grad();
    auto loss = batch_loss(net, b);
    loss.backward();
    torch::nn::utils::clip_grad_norm_(net->parameters(), 1.0);
    adam.step();
    const double l = loss.item<double>();
    compute_ms += phase.ms();
    if (step == start) report.first_loss = l;
    running += l;
    ++since;
    const bool last = step + 1 == opt.steps || (opt.time_limit_min > 0 && timer.ms() > opt.time_limit_min * 60000.0);
    if ((step + 1) % 50 == 0 || last) {
      report.train_curve.push_back({step + 1, running / since});
      report.final_loss = running / since;
      running = 0;
      since = 0;
    }
    if ((step + 1) % opt.eval_every == 0 || last) report.val_curve.push_back({step + 1, report.val_loss = validate()});
    char extra[240];
    const int done = step + 1 - start;
    // With a time limit the run ends at it, whatever the step count's ETA says.
    char limit[48] = "";
    if (opt.time_limit_min > 0)
      std::snprintf(limit, sizeof limit, ", time limit in %.0f s",
                    std::max(0.0, opt.time_limit_min * 60 - timer.ms() / 1000));
    std::snprintf(extra, sizeof extra,
                  "loss %.4f val %.4f lr %.1e %.1f samples/s (data %.0f ms, net %.0f ms per step)%s", l,
                  report.val_loss, lr, done * opt.batch / std::max(1e-3, timer.ms() / 1000), wait_ms / done,
                  compute_ms / done, limit);
    bar.update(static_cast<std::size_t>(step + 1), extra);
    if ((step + 1) % opt.checkpoint_every == 0 || last) {
      save_checkpoint(step + 1);
      write_curves(opt.out_dir, report);
    }
    if (last) {
      ++step;
      break;
    }
  }
  bar.finish();
  report.steps = step;
  report.seconds = timer.ms() / 1000;
  if (report.val_curve.empty()) report.val_curve.push_back({step, report.val_loss = validate()});
  std::ostringstream extra;
  extra << "training:\n  steps: " << step << "\n  batch: " << opt.batch << "\n  points: " << opt.data.points
        << "\n  seed: " << opt.seed << "\n  val_seed: " << opt.val_seed << "\n  lr: " << opt.lr
        << "\n  clearance_penalty: " << opt.data.clearance_penalty << "\n  image_side: " << opt.data.image_side
        << "\n  narrow_share: " << opt.data.narrow_share << "\n  shapes: " << opt.data.shapes
        << "\n  arm_joints: " << opt.arm_joints << "\n  arms: " << (opt.arm_joints > 0 ? opt.arms : 0)
        << "\n  init: " << (opt.init_dir.empty() ? "none" : opt.init_dir) << "\n  seconds: " << report.seconds
        << "\n  final_train_loss: " << report.final_loss << "\n  final_val_loss: " << report.val_loss << "\n";
  save_hof(net, opt.out_dir, extra.str());
  write_curves(opt.out_dir, report);
  return report;
}

}  // namespace c2g
