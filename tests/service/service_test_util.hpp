#pragma once
// Helpers of the service integration tests: servers in child processes (real transports, no intraprocess
// shortcut), a per-test DDS domain, and generated workspace images.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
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

extern char** environ;

namespace c2g::test {

// C2G_DOMAIN_ID when set (the caller keeps runs apart), otherwise a random domain per test process, held with
// an flock on /tmp/c2g-domain-N.lock for the life of the process so that concurrent test processes (ctest -j,
// other checkouts) never share one.
inline int test_domain() {
  static int domain = [] {
    const char* env = std::getenv("C2G_DOMAIN_ID");
    if (env && *env) return std::atoi(env);
    std::random_device rd;
    std::mt19937 rng(rd() ^ static_cast<unsigned>(::getpid()));
    for (int attempt = 0; attempt < 1000; ++attempt) {
      int d = static_cast<int>(1 + rng() % 200);
      std::string lock = "/tmp/c2g-domain-" + std::to_string(d) + ".lock";
      int fd = ::open(lock.c_str(), O_RDWR | O_CREAT, 0666);
      if (fd >= 0 && ::flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // fd stays open: the lock is ours
      if (fd >= 0) ::close(fd);
    }
    return static_cast<int>(1 + rng() % 200);
  }();
  return domain;
}

// A c2g-server child process; SIGKILL in the destructor if still running.
class ServerProcess {
 public:
  explicit ServerProcess(std::vector<std::string> extra = {}) : extra_(std::move(extra)) {}
  ~ServerProcess() { kill(SIGKILL); }

  void start() {
    std::vector<std::string> args = {C2G_SERVER_BIN,
                                     "--domain",
                                     std::to_string(test_domain()),
                                     "--robots-dir",
                                     C2G_SOURCE_DIR "/models/robots",
                                     "--models-dir",
                                     C2G_SOURCE_DIR "/models",
                                     "--log-level",
                                     "warn"};
    args.insert(args.end(), extra_.begin(), extra_.end());
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    log_ = "/tmp/c2g-test-server-" + std::to_string(::getpid()) + "-" + std::to_string(counter()++) + ".log";
    posix_spawn_file_actions_addopen(&fa, 1, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    if (posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  bool running() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  const std::string& log_path() const { return log_; }
  std::string log() const {
    std::ifstream f(log_);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
  void kill(int sig) {
    if (pid_ <= 0) return;
    ::kill(pid_, sig);
    wait_exit(10.0);
  }
  // Exit status (or 128 + signal), -1 on timeout.
  int wait_exit(double timeout_s) {
    auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (pid_ > 0) {
      int st = 0;
      pid_t r = ::waitpid(pid_, &st, WNOHANG);
      if (r == pid_) {
        pid_ = -1;
        exit_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
        break;
      }
      if (std::chrono::steady_clock::now() > deadline) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return exit_;
  }

 private:
  static int& counter() {
    static int c = 0;
    return c;
  }
  std::vector<std::string> extra_;
  pid_t pid_ = -1;
  int exit_ = -1;
  std::string log_;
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
