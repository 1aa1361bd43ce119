#pragma once
// c2g::Client: the C++ client of the c2g planning service (DDS request/reply, docs/service.md). Its API speaks
// plain C++ types only (c2g/protocol/types.hpp); no generated wire type or Fast DDS header is needed to use it.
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
#include <chrono>
#include <cstdint>
#include <future>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "c2g/protocol/content_hash.hpp"
#include "c2g/protocol/dds_options.hpp"
#include "c2g/protocol/types.hpp"

namespace c2g {

struct ClientOptions {
  dds::ParticipantOptions dds;
  std::string client_id;            // "" = random 96-bit hex id; no * ? [ ] (it names a DDS partition)
  std::string server_id;            // "" = route by rendezvous hashing over the live servers
  double request_timeout_s = 30.0;  // default budget of one call, resends included
  // A request without reply is sent again after first_resend_s (plus the time its bytes take at 20 MB/s), then
  // after twice as long each time, at most resend_interval_s apart: a reply lost by a reader that just joined
  // is recovered quickly.
  double first_resend_s = 0.15;
  double resend_interval_s = 2.0;
  bool keep_uploads = true;  // keep uploads to re-send them after a server restart
  // A busy reply (the server's queue was full) is returned at once when 0; otherwise the request is sent
  // again after 50 ms, then twice as long each time up to 1 s apart, for up to this many seconds (within the
  // call's timeout). Each wait is drawn between half and all of its length so that clients refused together do
  // not come back together.
  double busy_retry_s = 0;
};

struct LoadReply {
  Status status = Status::kInternalError;
  std::string message;
  std::string workspace_id;
  std::string server_id;
  bool cache_hit = false;
  double load_ms = 0, server_ms = 0, round_trip_ms = 0;
};

struct PlanParams {
  std::string planner;   // "" = the server's default (astar unless configured)
  double timeout_s = 0;  // planner budget per goal (0 = server default)
  bool smooth = true;
  unsigned seed = 1;                       // of every random step (0 = random each call)
  TimingParams timing;                     // off by default; results then carry `timed`
  std::map<std::string, double> settings;  // the planner's settings over its defaults (docs/contract.md)
  double call_timeout_s = 0;               // whole call (0 = ClientOptions::request_timeout_s)
};

struct PlanReply {
  Status status = Status::kInternalError;
  std::string message;
  std::string server_id;
  bool cache_hit = false;
  bool reloaded = false;  // the workspace was re-uploaded after the server lost it
  double server_ms = 0, round_trip_ms = 0;
  std::vector<GoalResult> results;  // one per goal
};

struct CMapReply {
  Status status = Status::kInternalError;
  std::string message;
  std::vector<int> shape;      // cells per joint
  std::vector<uint8_t> cells;  // 1 = collision, joint 0 slowest (C order)
  std::vector<double> min, max;
};

struct ServerInfo {
  ServerStatus status;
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
  // Reply samples for other clients that reached this one (0: servers send replies in the asker's partition).
  uint64_t foreign_replies() const;
  // The server a key (workspace id or upload_key()) is routed to; "" when no server is known.
  std::string route(const std::string& key) const;

 private:
  struct Impl;
  ClientOptions opt_;
  std::string error_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace c2g
