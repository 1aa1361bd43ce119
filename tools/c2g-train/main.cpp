// c2g-train (also run as `c2g train`): trains the c2g-HOF network for a robot and writes a model directory. The one
// binary that loads LibTorch.
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>

#include "c2g/common/malloc_tunables.hpp"
#include "c2g/common/status.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/training/hof_training.hpp"

int main(int argc, char** argv) {
  // Small training steps page-fault heavily under glibc's default thresholds: 3x faster per step with these.
  c2g::reexec_with_malloc_tunables(argv,
                                   "glibc.malloc.mmap_threshold=4294967296:glibc.malloc.trim_threshold=4294967296");
  CLI::App app{"c2g-train (c2g train): train the c2g-HOF network on generated workspaces (CPU; CUDA not needed)"};
  auto* cmd = &app;
  auto opt = std::make_shared<c2g::TrainOptions>();
  bool convert = false;
  cmd->add_option("--robot", opt->robot_path, "robot description (not with --arm-joints)");
  cmd->add_option("--arm-joints", opt->arm_joints,
                  "train one model for every arm of this joint count (2 or 3) on randomly drawn arms instead")
      ->check(CLI::IsMember({2, 3}));
  cmd->add_option("--arms", opt->arms, "with --arm-joints: arms drawn for training")->capture_default_str();
  cmd->add_option("--init", opt->init_dir, "start from this model directory's weights and architecture");
  cmd->add_option("--out", opt->out_dir,
                  "model directory to write (weights.safetensors, model.yaml, losses, checkpoint)")
      ->required();
  cmd->add_option("--steps", opt->steps, "optimiser steps")->capture_default_str();
  cmd->add_option("--batch", opt->batch, "workspaces per step")->capture_default_str();
  cmd->add_option("--points", opt->data.points, "labelled configurations per workspace")->capture_default_str();
  cmd->add_option("--lr", opt->lr, "Adam learning rate (cosine decay to 5%)")->capture_default_str();
  cmd->add_option("--generator-lr-scale", opt->generator_lr_scale, "learning-rate factor of the weight generator")
      ->capture_default_str();
  cmd->add_option("--seed", opt->seed, "seed of the training workspaces")->capture_default_str();
  cmd->add_option("--val-seed", opt->val_seed, "seed of the held-out validation workspaces")->capture_default_str();
  cmd->add_option("--val-samples", opt->val_samples, "held-out validation workspaces")->capture_default_str();
  cmd->add_option("--threads", opt->threads, "LibTorch threads")->capture_default_str();
  cmd->add_option("--eval-every", opt->eval_every, "steps between validation passes")->capture_default_str();
  cmd->add_option("--checkpoint-every", opt->checkpoint_every, "steps between checkpoints")->capture_default_str();
  cmd->add_option("--time-limit", opt->time_limit_min, "stop and save after this many minutes (0: none)");
  cmd->add_flag("--resume", opt->resume, "continue from OUT/checkpoint");
  cmd->add_option("--hidden", opt->arch.hidden, "c2g MLP width")->capture_default_str();
  cmd->add_option("--latent", opt->arch.latent, "weight generator width")->capture_default_str();
  cmd->add_option("--goal-head", opt->arch.goal_head, "what the goal generates: full (every weight) or first_layer")
      ->check(CLI::IsMember({"full", "first_layer"}))
      ->capture_default_str();
  cmd->add_option("--goal-hidden", opt->arch.goal_hidden, "width of the first_layer goal head")->capture_default_str();
  cmd->add_option("--shapes", opt->data.shapes, "obstacle family of the generated workspaces: rects, mixed, shapes")
      ->check(CLI::IsMember({"rects", "mixed", "shapes"}))
      ->capture_default_str();
  cmd->add_option("--image-side", opt->data.image_side, "pixels per side of generated workspaces")
      ->capture_default_str();
  cmd->add_option("--clearance-penalty", opt->data.clearance_penalty, "label cost factor next to C-obstacles")
      ->capture_default_str();
  cmd->add_option("--narrow-share", opt->data.narrow_share, "share of narrow-passage workspaces")
      ->capture_default_str();
  cmd->add_flag("--convert-pt", convert,
                "only convert OUT/weights.pt (a model of an older c2g) into OUT/weights.safetensors, then exit");
  CLI11_PARSE(app, argc, argv);
  try {
    if (convert) {
      if (opt->robot_path.empty()) throw c2g::InputError("--convert-pt needs the model's robot (--robot)");
      c2g::convert_torch_weights(opt->out_dir, *c2g::load_robot(opt->robot_path));
      std::cout << "wrote " << opt->out_dir << "/" << c2g::kHofWeightsFile << "\n";
      return 0;
    }
    const c2g::TrainReport r = c2g::train_hof(*opt);
    std::cout << "trained " << r.steps << " steps in " << r.seconds << " s; train loss " << r.first_loss << " -> "
              << r.final_loss << ", held-out validation loss " << r.val_loss << "\n";
    return 0;
  } catch (const c2g::InputError& e) {
    std::cerr << "c2g train: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "c2g train: internal error: " << e.what() << "\n";
    return 3;
  }
}
