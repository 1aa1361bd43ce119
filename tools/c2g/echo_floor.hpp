#pragma once
// The DDS floor of the service (issue 22), for `c2g bench-service`: a bare echo service on the service's own topics,
// types, QoS and partitions (requests in the server's partition, replies in each client's), with no c2g logic in it.
// Its server runs as a child process (`c2g echo-serve`), as the real server does, so that both go through the same
// transport; its clients each have their own participant, as the bench's clients do. A request gets at once a reply of
// a given size: one result with `waypoints` waypoints of the request's start's size, and the timing entries a plan
// reply carries.
#include <memory>
#include <string>

#include "c2g/msg/c2g.h"
#include "c2g/protocol/dds_options.hpp"

namespace c2g::tool {

// Serves until SIGTERM or SIGINT; returns the exit status.
int run_echo_server(const dds::ParticipantOptions& opt, int waypoints);

class EchoClient {
 public:
  explicit EchoClient(const dds::ParticipantOptions& opt);
  ~EchoClient();
  EchoClient(const EchoClient&) = delete;
  EchoClient& operator=(const EchoClient&) = delete;
  // Waits until an echo server's request reader and reply writer have matched this client's (false on timeout).
  bool connect(double timeout_s);
  // Sends `req` (its client id and request id are set here) and waits for its reply: false on timeout.
  bool call(msg::Request req, double timeout_s);
  const std::string& error() const { return error_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string error_;
};

}  // namespace c2g::tool
