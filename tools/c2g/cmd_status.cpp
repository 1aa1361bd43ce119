// c2g status: asks the domain's servers for their status (the status topic) and exits 0 only when a server
// answered, is matched for requests and replies, and is accepting work. The container's HEALTHCHECK runs it, so
// it is bounded by --timeout and prints one line per server (or JSON).
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "c2g/client/client.hpp"
#include "c2g/common/status.hpp"
#include "commands.hpp"

namespace c2g::tool {

namespace {

struct StatusOptions {
  int domain = -1;
  std::string server;
  std::string security;
  std::string listen = "127.0.0.1";
  std::vector<std::string> peers;
  double timeout_s = 5.0;
  bool json = false;
};

nlohmann::json to_json(const ServerStatus& s) {
  return {{"server_id", s.server_id},
          {"protocol", s.protocol},
          {"version", s.version},
          {"host", s.host},
          {"pid", s.pid},
          {"uptime_s", s.uptime_s},
          {"accepting", s.accepting},
          {"workers", s.workers},
          {"requests", s.requests},
          {"replies_ok", s.replies_ok},
          {"replies_error", s.replies_error},
          {"cache_entries", s.cache.size()},
          {"cache_bytes", s.cache_bytes},
          {"robots", s.robots},
          {"planners", s.planners},
          {"default_timeout_s", s.default_timeout_s},
          {"max_timeout_s", s.max_timeout_s}};
}

int run_status(const StatusOptions& o) {
  if (!(o.timeout_s > 0)) {
    std::ostringstream os;
    os << "--timeout must be above 0 s (got " << o.timeout_s << ")";
    throw InputError(os.str());
  }
  ClientOptions co;
  co.dds.domain = o.domain;
  co.dds.security_dir = o.security;
  co.dds.listen = o.listen;
  co.dds.peers = o.peers;
  co.server_id = o.server;
  Client client(co);
  const bool answered = client.connect(o.timeout_s);
  std::vector<ServerStatus> servers;
  if (answered) {
    for (const auto& info : client.servers()) {
      if (o.server.empty() || info.status.server_id == o.server) servers.push_back(info.status);
    }
  }
  bool accepting = false;
  for (const auto& s : servers) accepting = accepting || s.accepting;
  if (o.json) {
    nlohmann::json j{{"ok", accepting}, {"servers", nlohmann::json::array()}};
    for (const auto& s : servers) j["servers"].push_back(to_json(s));
    if (!answered) j["message"] = client.last_error();
    std::cout << j.dump() << std::endl;
  } else {
    for (const auto& s : servers) {
      std::cout << s.server_id << ": " << (s.accepting ? "accepting" : "shutting down") << ", up " << std::fixed
                << std::setprecision(1) << s.uptime_s << " s, " << s.workers << " workers, " << s.requests
                << " requests (" << s.replies_ok << " ok, " << s.replies_error << " errors), " << s.cache.size()
                << " workspaces cached\n";
    }
  }
  if (!answered) {
    std::cerr << "c2g status: " << client.last_error() << "\n";
    return 1;
  }
  if (!accepting) {
    std::cerr << "c2g status: no server that answered is accepting work (shutting down)\n";
    return 1;
  }
  return 0;
}

}  // namespace

void register_status(CLI::App& app, Registry& reg) {
  auto* cmd = app.add_subcommand("status", "ask the running servers for their status; exit 1 when none answers");
  auto o = std::make_shared<StatusOptions>();
  cmd->add_option("--domain", o->domain, "DDS domain (default: C2G_DOMAIN_ID, else 0)");
  cmd->add_option("--server", o->server, "only this server id (default: any server of the domain)");
  cmd->add_option("--security", o->security,
                  "DDS Security identity folder (scripts/make_security.sh; default: C2G_SECURITY_DIR, else none)");
  cmd->add_option("--listen", o->listen, "IPv4 address of this host's interface to use (default 127.0.0.1)");
  cmd->add_option("--peer", o->peers, "IPv4 address of a server's host (repeatable; with --listen)");
  cmd->add_option("--timeout", o->timeout_s, "seconds to wait for a server's status")->capture_default_str();
  cmd->add_flag("--json", o->json, "print {ok, servers: [...]} as JSON");
  reg.push_back({cmd, [o] { return run_status(*o); }});
}

}  // namespace c2g::tool
