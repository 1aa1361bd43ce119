#pragma once
// The c2g planning server: DDS request/reply (docs/service.md) on top of the engine's PlanningScene, with a
// per-workspace cache and worker threads. No geometry here: everything spatial is the engine's.
#include <atomic>
#include <memory>
#include <string>

#include "c2g/server/config.hpp"

namespace c2g::server {

class Server {
 public:
  explicit Server(ServerConfig cfg);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Creates the DDS entities and the workers; false (and *error) on failure.
  bool start(std::string* error);
  // Stops taking requests, answers the queued ones "shutting down" (a running multi-goal request stops between
  // goals, running planners with kTimeout), announces the shutdown on the status topic, deletes the
  // DDS entities. Idempotent; also run by the destructor.
  void stop();
  const std::string& id() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// `c2g serve` / `c2g-server`: runs a server until SIGINT or SIGTERM. Returns the process exit status.
int run_server(const ServerConfig& cfg);

}  // namespace c2g::server
