#pragma once
// Helpers of the service integration tests: servers in child processes (real transports, no intraprocess
// shortcut; c2g/server/server_process.hpp, shared with `c2g bench-service`), a per-test DDS domain, and generated
// workspace images.
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "c2g/client/client.hpp"
#include "c2g/server/server_process.hpp"

namespace c2g::test {

// The test process's DDS domain (server_process.hpp: C2G_DOMAIN_ID, else a free one held for the process).
inline int test_domain() { return server::pick_free_domain(); }

// A c2g-server child process on the test domain with the shipped robots and models; SIGKILL in the destructor if
// still running.
class ServerProcess : public server::ServerProcess {
 public:
  explicit ServerProcess(std::vector<std::string> extra = {}) : server::ServerProcess(args(extra), next_log()) {
    set_stop_signal(SIGKILL);
  }
  void start() { server::ServerProcess::start(); }

 private:
  static std::vector<std::string> args(const std::vector<std::string>& extra) {
    std::vector<std::string> a = {C2G_SERVER_BIN,
                                  "--domain",
                                  std::to_string(test_domain()),
                                  "--robots-dir",
                                  C2G_SOURCE_DIR "/models/robots",
                                  "--models-dir",
                                  C2G_SOURCE_DIR "/models",
                                  "--log-level",
                                  "warn"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  static std::string next_log() {
    static int counter = 0;
    return "/tmp/c2g-test-server-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".log";
  }
};

inline ClientOptions client_options() {
  ClientOptions o;
  o.dds.domain = test_domain();
  o.resend_interval_s = 0.5;
  o.request_timeout_s = 30;
  return o;
}

// Binary PGM (OpenCV decodes it): white (free) except for `boxes` black squares placed by `seed`, kept away
// from the planar2 base at (0.5, 0.5) m so that start configurations near q = 0 stay free.
inline std::vector<uint8_t> pgm_image(int side, int seed, int boxes, int box_side) {
  std::string header = "P5\n" + std::to_string(side) + " " + std::to_string(side) + "\n255\n";
  std::vector<uint8_t> out(header.begin(), header.end());
  std::vector<uint8_t> px(static_cast<std::size_t>(side) * side, 255);
  std::mt19937 rng(static_cast<unsigned>(seed));
  for (int b = 0; b < boxes; ++b) {
    int r0, c0;
    do {
      r0 = static_cast<int>(rng() % (side - box_side));
      c0 = static_cast<int>(rng() % (side - box_side));
    } while (std::abs(r0 + box_side / 2 - side / 2) < side / 8 && std::abs(c0 + box_side / 2 - side / 2) < side / 8);
    for (int r = r0; r < r0 + box_side; ++r) {
      for (int c = c0; c < c0 + box_side; ++c) px[static_cast<std::size_t>(r) * side + c] = 0;
    }
  }
  out.insert(out.end(), px.begin(), px.end());
  return out;
}

inline WorkspaceUpload planar_upload(int seed, int boxes = 3) {
  WorkspaceUpload up;
  up.robot = "planar2";
  up.kind = "image";
  up.name = "test-" + std::to_string(seed) + ".pgm";
  up.data = pgm_image(256, seed, boxes, 12);
  return up;
}

}  // namespace c2g::test
