// c2g-server: the planning server as its own binary (same as `c2g serve`), for containers and the tests.
#include <iostream>

#include "c2g/server/server.hpp"

int main(int argc, char** argv) {
  CLI::App app{"c2g planning server (DDS request/reply; see docs/service.md)"};
  c2g::server::ServerFlags flags;
  flags.add_to(app);
  CLI11_PARSE(app, argc, argv);
  try {
    return c2g::server::run_server(flags.apply());
  } catch (const std::exception& e) {
    std::cerr << "c2g-server: " << e.what() << "\n";
    return 2;
  }
}
