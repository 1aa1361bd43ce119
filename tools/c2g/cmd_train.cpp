// c2g train: runs c2g-train, the trainer, which alone loads LibTorch (c2g itself stays light to start).
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"

namespace c2g::tool {

void register_train(CLI::App& app, Registry& reg) {
  // Listed for --help; main() hands `c2g train ...` to c2g-train before parsing (forward_train).
  auto* cmd =
      app.add_subcommand("train", "train the c2g-HOF network (runs c2g-train; `c2g train --help` lists options)");
  cmd->allow_extras()->prefix_command();
  reg.push_back({cmd, [] { return 0; }});
}

int forward_train(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) != "train") return -1;
  std::vector<char*> args{const_cast<char*>("c2g-train")};
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  std::error_code ec;
  const auto beside = std::filesystem::read_symlink("/proc/self/exe", ec).parent_path() / "c2g-train";
  if (!ec && std::filesystem::exists(beside)) execv(beside.c_str(), args.data());
  execvp("c2g-train", args.data());  // returns only when c2g-train is not on PATH either
  std::cerr << "c2g train: the trainer c2g-train is not installed beside " << argv[0]
            << " or on PATH (it is built with LibTorch: -DC2G_BUILD_TRAINING=ON)\n";
  return 2;
}

}  // namespace c2g::tool
