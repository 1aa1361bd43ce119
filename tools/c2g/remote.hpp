#pragma once
// Options and helpers of the sub-commands that talk to a running server (load, and plan/cmap without --local).
// Header-only so that builds without the service (C2G_BUILD_SERVICE=OFF) need not exclude a source file.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "c2g/client/client.hpp"
#include "c2g/cmap/cmap.hpp"
#include "c2g/common/status.hpp"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/robot/robot_files.hpp"
#include "c2g/server/engine_protocol.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "no_server_error.hpp"
#include "scene_options.hpp"

namespace c2g::tool {

struct RemoteOptions {
  int domain = -1;
  std::string server;
  std::string security;  // DDS Security identity folder; "" = C2G_SECURITY_DIR, else none
  double connect_timeout_s = 10.0;
  double call_timeout_s = 120.0;
  bool send_path = false;
  bool require = false;              // --remote: no fallback to the in-process path
  std::string listen = "127.0.0.1";  // the interface to use; another address opens the client to that network
  std::vector<std::string> peers;    // servers' listen addresses on other hosts
  CLI::Option* timeout_flag = nullptr;

  void add(CLI::App* app) {
    app->add_option("--domain", domain, "DDS domain (default: C2G_DOMAIN_ID, else 0)");
    app->add_option("--server", server, "server id (default: chosen by rendezvous hashing)");
    app->add_option("--security", security,
                    "DDS Security identity folder (scripts/make_security.sh; default: C2G_SECURITY_DIR, else none)");
    timeout_flag =
        app->add_option("--connect-timeout", connect_timeout_s, "seconds to wait for a server")->capture_default_str();
    app->add_option("--listen", listen, "IPv4 address of this host's interface to use (default 127.0.0.1)");
    app->add_option("--peer", peers, "IPv4 address of a server's host (repeatable; with --listen)");
    app->add_option("--call-timeout", call_timeout_s, "seconds to wait for a reply")->capture_default_str();
    app->add_flag("--send-path", send_path, "send the workspace path (read by the server) instead of its bytes");
  }
  // For plan/cmap: a server is used when one answers within --connect-timeout, else the command runs in-process
  // (with a note on stderr) unless --remote is given.
  void add_for_fallback(CLI::App* app) {
    // Discovery on loopback takes 0.1-1 s here (Fast DDS resends endpoint data once a second); a miss only means
    // planning in this process.
    connect_timeout_s = 2.0;
    add(app);
    app->add_flag("--remote", require, "fail instead of running in-process when no server answers");
  }

  // nullptr when no server answered and the caller may fall back; throws NoServerError when --remote was given.
  // Under --remote without --connect-timeout a server is waited for longer: discovery across a lossy network, or
  // with DDS Security's handshakes, takes seconds (docs/reliability.md).
  double wait_s() const {
    constexpr double kRemoteConnectTimeoutS = 30.0;
    return require && timeout_flag && timeout_flag->count() == 0 ? kRemoteConnectTimeoutS : connect_timeout_s;
  }

  std::unique_ptr<Client> try_connect() const {
    auto c = client();
    if (c->connect(wait_s())) return c;
    if (require) throw NoServerError(c->last_error());
    std::cerr << "note: no c2g server answered within " << wait_s() << " s; running in this process\n";
    return nullptr;
  }

  // Throws NoServerError when no server answers.
  std::unique_ptr<Client> connect() const {
    auto c = client();
    if (!c->connect(wait_s())) throw NoServerError(c->last_error() + " (start one with `c2g serve`, or use --local)");
    return c;
  }

 private:
  std::unique_ptr<Client> client() const {
    ClientOptions o;
    o.dds.domain = domain;
    o.dds.security_dir = security;
    o.dds.listen = listen;
    o.dds.peers = peers;
    o.server_id = server;
    o.request_timeout_s = call_timeout_s;
    return std::make_unique<Client>(o);
  }
};

// The upload for SceneOptions' robot file and workspace: the robot file's text travels with it (a server
// recognises its own robot files, and the files they name, and attaches their learned models), and so do the URDF
// and meshes it names.
inline WorkspaceUpload make_upload(SceneOptions& so, bool send_path) {
  WorkspaceUpload up;
  RobotFilePayload rp = read_robot_file_payload(so.robot);
  up.robot_yaml = std::move(rp.text);
  for (auto& [name, data] : rp.files) up.robot_files.push_back({name, std::move(data)});
  if (!rp.why.empty()) std::cerr << "c2g: sending " << so.robot << " without its files: " << rp.why << "\n";
  static_cast<WorkspaceParams&>(up) = server::to_params(so.resolved_spec());
  up.name = so.workspace;
  if (send_path) {
    up.path = std::filesystem::absolute(so.workspace).lexically_normal().string();  // servers take absolute paths
  } else {
    up.data = read_file_bytes(so.workspace);
  }
  return up;
}

// Loads the workspace on a server; throws InputError with the server's message on failure.
inline std::string remote_load(Client& client, SceneOptions& so, const RemoteOptions& ro, LoadReply* out = nullptr) {
  LoadReply r = client.load_workspace(make_upload(so, ro.send_path), ro.call_timeout_s);
  if (out) *out = r;
  if (r.status != Status::kOk) {
    throw InputError(std::string("load failed: ") + to_string(r.status) + ": " + r.message);
  }
  return r.workspace_id;
}

// A server's answer to one plan, as the engine's result type (so that the tool prints it the same way).
inline PlanResult to_plan_result(const PlanReply& r, const std::string& planner) {
  PlanResult out;
  if (!r.results.empty()) {
    out = server::to_plan_result(r.results[0]);
  } else {
    out.status = r.status;
    out.message = r.message;
  }
  if (out.planner.empty()) out.planner = planner;
  out.time_ms["round_trip"] = r.round_trip_ms;
  return out;
}

inline PlanResult remote_plan(Client& client, SceneOptions& so, const RemoteOptions& ro, const PlanRequest& req) {
  std::string ws = remote_load(client, so, ro);
  PlanParams p;
  p.planner = req.planner;
  p.timeout_s = req.options.timeout_s;
  p.smooth = req.options.smooth;
  p.seed = req.options.seed;
  p.settings = req.settings;
  p.timing = server::to_timing_params(req.options.timing_options, req.options.timing);
  p.call_timeout_s = ro.call_timeout_s;
  PlanReply r = client.plan(ws, std::vector<double>(req.start.data(), req.start.data() + req.start.size()),
                            {std::vector<double>(req.goal.data(), req.goal.data() + req.goal.size())}, p);
  return to_plan_result(r, req.planner);
}

// The server's centre-state C-map; throws InputError with the server's message on failure.
inline CMap remote_cmap(Client& client, SceneOptions& so, const RemoteOptions& ro) {
  std::string ws = remote_load(client, so, ro);
  CMapReply r = client.cmap(ws, ro.call_timeout_s);
  if (r.status != Status::kOk) {
    throw InputError(std::string("cmap failed: ") + to_string(r.status) + ": " + r.message);
  }
  CMap m;
  m.n = r.shape;
  m.cells = std::move(r.cells);
  for (std::size_t j = 0; j < r.min.size() && j < r.max.size(); ++j) m.limits.push_back({r.min[j], r.max[j]});
  return m;
}

}  // namespace c2g::tool
