#pragma once
// c2g::Client: the C++ client of the c2g planning service (DDS request/reply, docs/service.md).
//
//   c2g::Client client;                                 // domain from C2G_DOMAIN_ID, loopback only
//   if (!client.connect(10.0)) { std::cerr << client.last_error(); }
//   c2g::WorkspaceUpload up;  up.robot = "planar2";  up.data = bytes;  up.name = "map.png";
//   auto ws = client.load_workspace(up);               // ws.status, ws.workspace_id
//   auto r = client.plan(ws.workspace_id, {0, 0}, {{1, 1}, {2, -1}}, "astar");
//
// Calls block (or return a future) and never throw for service outcomes: every failure is a status (timeout
// included) with a message. Requests that get no reply are re-sent with the same request id (the server answers
// a repeat idempotently); after a server restart, a plan on a workspace the server no longer knows triggers one
// automatic re-upload of that workspace (kept by the client) and a retry.
#include <array>
#include <chrono>
#include <cstdint>
#include <future>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "c2g/client/dds.hpp"
#include "c2g/msg/c2g.h"

namespace c2g {

using WireStatus = c2g::msg::Status;
// "ok", "start_in_collision", ... (the contract names of DESIGN.md section 2).
const char* wire_status_name(WireStatus s);

struct ClientOptions {
  dds::ParticipantOptions dds;
  std::string client_id;            // "" = random UUID-like id
  std::string server_id;            // "" = route by rendezvous hashing over the live servers
  double request_timeout_s = 30.0;  // default budget of one call, resends included
  double resend_interval_s = 2.0;   // a request without reply is sent again after this long
  bool keep_uploads = true;         // keep uploads to re-send them after a server restart
};

// What to load. Either inline bytes (`data`) or a `path` readable by the server.
struct WorkspaceUpload {
  std::string robot;       // robot file name on the server (e.g. "planar2"), or
  std::string robot_yaml;  // the robot file's text
  std::string kind;        // image | depth | octomap | "" (guess from name)
  std::string name;        // file name
  std::vector<uint8_t> data;
  std::string path;
  double mpp = 0;  // 0 = server default
  int threshold = 0;
  double extrude = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::array<double, 3> cam_pos{0, 0, 1};
  std::array<double, 3> cam_rpy{3.14159265358979, 0, 0};
  double depth_resolution = 0;
  double max_range = 0;
  bool has_base = false;
  std::array<double, 3> base{0, 0, 0};
};

struct LoadReply {
  WireStatus status = WireStatus::STATUS_INTERNAL_ERROR;
  std::string message;
  std::string workspace_id;
  std::string server_id;
  bool cache_hit = false;
  double load_ms = 0, server_ms = 0, round_trip_ms = 0;
};

struct PlanParams {
  std::string planner = "astar";
  double timeout_s = 0;  // planner budget per goal (0 = server default)
  bool smooth = true;
  unsigned seed = 1;
  double call_timeout_s = 0;  // whole call (0 = ClientOptions::request_timeout_s)
};

struct GoalResult {
  WireStatus status = WireStatus::STATUS_INTERNAL_ERROR;
  std::string message;
  std::string planner;
  std::vector<std::vector<double>> trajectory;
  double length = 0;
  bool verified = false, repaired = false;
  std::map<std::string, double> time_ms;
};

struct PlanReply {
  WireStatus status = WireStatus::STATUS_INTERNAL_ERROR;
  std::string message;
  std::string server_id;
  bool cache_hit = false;
  bool reloaded = false;  // the workspace was re-uploaded after the server lost it
  double server_ms = 0, round_trip_ms = 0;
  std::vector<GoalResult> results;  // one per goal
};

struct CMapReply {
  WireStatus status = WireStatus::STATUS_INTERNAL_ERROR;
  std::string message;
  std::vector<int> shape;
  std::vector<uint8_t> cells;
  std::vector<double> min, max;
};

struct ServerInfo {
  c2g::msg::ServerStatus status;
  std::chrono::steady_clock::time_point seen;
};

class Client {
 public:
  explicit Client(ClientOptions opt = {});
  ~Client();
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;

  // Creates the DDS entities and waits until a server is matched and has announced itself. False on timeout
  // or DDS failure (see last_error()).
  bool connect(double timeout_s = 10.0);
  bool connected() const;
  const std::string& last_error() const { return error_; }
  const std::string& client_id() const { return opt_.client_id; }

  LoadReply load_workspace(const WorkspaceUpload& up, double call_timeout_s = 0);
  PlanReply plan(const std::string& workspace_id, const std::vector<double>& start,
                 const std::vector<std::vector<double>>& goals, const PlanParams& params = {});
  // Runs plan() on its own thread; the Client must outlive the future.
  std::future<PlanReply> plan_async(const std::string& workspace_id, const std::vector<double>& start,
                                    const std::vector<std::vector<double>>& goals, const PlanParams& params = {});
  CMapReply cmap(const std::string& workspace_id, double call_timeout_s = 0);
  LoadReply drop_workspace(const std::string& workspace_id, double call_timeout_s = 0);

  // Servers that announced themselves recently on the status topic (newest status of each).
  std::vector<ServerInfo> servers() const;
  // Reply samples for other clients that reached this one (0 when the servers filter for us).
  uint64_t foreign_replies() const;
  // The server a key (workspace id or upload key) is routed to; "" when no server is known.
  std::string route(const std::string& key) const;
  // Low level: sends `req` (client_id and request_id are filled in) and waits for its reply, re-sending it
  // after resend_interval_s; status STATUS_TIMEOUT when none came within timeout_s.
  c2g::msg::Reply call(c2g::msg::Request req, double timeout_s, const std::string& route_key);

 private:
  struct Impl;
  ClientOptions opt_;
  std::string error_;
  std::unique_ptr<Impl> impl_;
};

// Routing key of an upload: the same upload (robot, parameters, bytes or path) gives the same key in every
// client, so all clients send it to the same server.
std::string upload_key(const WorkspaceUpload& up);

}  // namespace c2g
