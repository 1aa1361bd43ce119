#pragma once
// Sub-commands of the `c2g` tool. Each file registers one sub-command and the function that runs it; main()
// parses the command line and runs the selected one. A runner returns the process exit status.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace c2g::tool {

struct Command {
  CLI::App* app;
  std::function<int()> run;
};
using Registry = std::vector<Command>;

void register_cmap(CLI::App& app, Registry& reg);
void register_plan(CLI::App& app, Registry& reg);
void register_render(CLI::App& app, Registry& reg);
void register_train(CLI::App& app, Registry& reg);
void register_bench(CLI::App& app, Registry& reg);
void register_bench_service(CLI::App& app, Registry& reg);
void register_serve(CLI::App& app, Registry& reg);
void register_load(CLI::App& app, Registry& reg);
void register_status(CLI::App& app, Registry& reg);
void register_dataset(CLI::App& app, Registry& reg);
void register_robot(CLI::App& app, Registry& reg);
void register_arms(CLI::App& app, Registry& reg);

// `c2g train ...` runs c2g-train with the same arguments (it does not return then); -1 for any other command.
int forward_train(int argc, char** argv);

}  // namespace c2g::tool
