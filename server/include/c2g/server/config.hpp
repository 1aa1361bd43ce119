#pragma once
// Server configuration: a YAML file (docs/service.md lists the keys) and command-line flags; flags win.
#include <CLI/CLI.hpp>
#include <cstddef>
#include <string>

#include "c2g/protocol/dds_options.hpp"
#include "c2g/server/planning_service.hpp"

namespace c2g::server {

// The service's own options (planning_service.hpp) and those of the DDS adapter around it.
struct ServerConfig : ServiceOptions {
  std::string id;               // "" = <hostname>-<pid>
  dds::ParticipantOptions dds;  // domain, loopback-only switch, Fast DDS profile, buffers
  int workers = 0;              // plan/cmap threads; 0 = max(2, hardware threads)
  int load_workers = 1;         // workspace loads run apart so they never stall warm queries
  // Requests waiting for a worker, per kind; one more is answered busy at once (0 = no bound). A queued
  // load holds its upload's bytes (up to 256 MB), so loads get the smaller bound.
  std::size_t max_queued_plans = 1024;  // plan, C-map and drop requests
  std::size_t max_queued_loads = 16;
  double status_period_s = 1.0;
  double match_wait_s = 5.0;       // how long a reply waits for the client's reply reader to match
  std::size_t reply_cache = 1024;  // replies kept to answer re-sent requests idempotently
  std::string log_level = "info";
};

// Reads the YAML file into cfg (keys absent from the file keep their value); throws std::runtime_error naming
// the bad key.
void load_config_file(const std::string& path, ServerConfig* cfg);

// Flags of `c2g serve` and `c2g-server`. Call apply() after parsing: it reads --config first, then the flags
// given on the command line on top.
class ServerFlags {
 public:
  void add_to(CLI::App& app);
  ServerConfig apply() const;

 private:
  std::string config_path_;
  ServerConfig v_;
  CLI::App* app_ = nullptr;
};

}  // namespace c2g::server
