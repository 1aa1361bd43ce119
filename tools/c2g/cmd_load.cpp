// c2g load: uploads a workspace to a running server and prints its workspace id (content-derived: the same
// files and options always give the same id, and a second upload is a cache hit).
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "remote.hpp"

namespace c2g::tool {

void register_load(CLI::App& app, Registry& reg) {
  auto* cmd = app.add_subcommand("load", "upload a workspace to a running server (c2g serve); prints its id");
  auto so = std::make_shared<SceneOptions>();
  auto ro = std::make_shared<RemoteOptions>();
  auto json = std::make_shared<bool>(false);
  so->add(cmd, false);
  ro->add(cmd);
  cmd->add_flag("--json", *json, "print status, workspace id, server and timings as JSON");
  reg.push_back({cmd, [=] {
                   auto client = ro->connect();
                   LoadReply r;
                   try {
                     remote_load(*client, *so, *ro, &r);
                   } catch (const InputError& e) {
                     if (r.status == Status::kInternalError && r.message.empty()) throw;
                   }
                   if (*json) {
                     nlohmann::json j{{"status", to_string(r.status)}, {"workspace_id", r.workspace_id},
                                      {"server_id", r.server_id},      {"cache_hit", r.cache_hit},
                                      {"load_ms", r.load_ms},          {"round_trip_ms", r.round_trip_ms}};
                     if (!r.message.empty()) j["message"] = r.message;
                     std::cout << j.dump() << std::endl;
                   } else if (r.status == Status::kOk) {
                     std::cout << r.workspace_id << "\n";
                     std::cerr << "loaded on " << r.server_id << (r.cache_hit ? " (cached)" : "") << " in "
                               << r.round_trip_ms << " ms\n";
                   } else {
                     std::cerr << to_string(r.status) << ": " << r.message << "\n";
                   }
                   return r.status == Status::kOk ? 0 : 1;
                 }});
}

}  // namespace c2g::tool
