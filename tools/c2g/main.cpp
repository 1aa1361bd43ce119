// c2g: learned cost-to-go motion planning. `c2g --help` lists the sub-commands.
#include <cstring>
#include <iostream>

#include "c2g/common/malloc_tunables.hpp"
#include "c2g/common/status.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  if (const int rc = c2g::tool::forward_train(argc, argv); rc >= 0) return rc;
  // The long-running service commands: the goal cache's fresh memory page-faulted at every new goal until the cache
  // filled (a warm plan 0.022 -> 0.013 ms with transparent huge pages for malloc's heap; docs/design.md section 5).
  // bench-service measures its in-process path, its server and its echo floor in the same setting (children inherit).
  if (argc > 1 && (std::strcmp(argv[1], "serve") == 0 || std::strcmp(argv[1], "bench-service") == 0))
    c2g::reexec_with_malloc_tunables(argv, "glibc.malloc.hugetlb=1");
  CLI::App app{"c2g: learned cost-to-go motion planning for arms (C-maps, planners, training, DDS service)"};
  app.require_subcommand(1);
  c2g::tool::Registry reg;
  c2g::tool::register_cmap(app, reg);
  c2g::tool::register_plan(app, reg);
  c2g::tool::register_render(app, reg);
  c2g::tool::register_train(app, reg);
  c2g::tool::register_dataset(app, reg);
  c2g::tool::register_robot(app, reg);
  c2g::tool::register_arms(app, reg);
  c2g::tool::register_bench(app, reg);
#ifdef C2G_WITH_SERVICE
  c2g::tool::register_serve(app, reg);
  c2g::tool::register_load(app, reg);
  c2g::tool::register_status(app, reg);
  c2g::tool::register_bench_service(app, reg);
#endif
  CLI11_PARSE(app, argc, argv);
  for (auto& cmd : reg) {
    if (cmd.app->parsed()) {
      try {
        return cmd.run();
      } catch (const c2g::InputError& e) {
        std::cerr << "c2g " << cmd.app->get_name() << ": " << e.what() << "\n";
        return 2;
      } catch (const std::exception& e) {
        std::cerr << "c2g " << cmd.app->get_name() << ": internal error: " << e.what() << "\n";
        return 3;
      }
    }
  }
  return 1;
}
