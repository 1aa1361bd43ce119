// run_server(): a server until SIGINT or SIGTERM (`c2g serve`, `c2g-server`).
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <thread>

#include "c2g/server/server.hpp"

namespace c2g::server {

namespace {
std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal = sig; }
}  // namespace

int run_server(const ServerConfig& cfg) {
  spdlog::set_level(spdlog::level::from_str(cfg.log_level));
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  Server server(cfg);
  std::string error;
  if (!server.start(&error)) {
    spdlog::error("cannot start the server: {}", error);
    return 1;
  }
  while (g_signal == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  spdlog::info("signal {}: shutting down", g_signal.load());
  server.stop();
  return 0;
}

}  // namespace c2g::server
