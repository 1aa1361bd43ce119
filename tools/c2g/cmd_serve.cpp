// c2g serve: runs the planning server (DDS request/reply, docs/service.md) until SIGINT or SIGTERM.
#include "c2g/server/server.hpp"
#include "commands.hpp"

namespace c2g::tool {

void register_serve(CLI::App& app, Registry& reg) {
  auto* cmd = app.add_subcommand("serve", "run the planning server (DDS) until Ctrl-C / SIGTERM");
  auto flags = std::make_shared<server::ServerFlags>();
  flags->add_to(*cmd);
  reg.push_back({cmd, [flags] { return server::run_server(flags->apply()); }});
}

}  // namespace c2g::tool
