#pragma once
// A c2g server as a child process, and a DDS domain of its own, for the service tests and `c2g bench-service`
// (one helper for both: they start servers the same way). POSIX only; no engine or DDS in it.
#include <sys/types.h>

#include <string>
#include <vector>

namespace c2g::server {

// C2G_DOMAIN_ID when set (the caller keeps runs apart); otherwise a domain in 1..200 held for the life of the
// process with an flock on /tmp/c2g-domain-N.lock, so that concurrent test and benchmark processes (ctest -j,
// other checkouts) never share one. The same value on every call in a process.
int pick_free_domain();

class ServerProcess {
 public:
  // argv[0] is the program (c2g-server, or the c2g binary with "serve"); stdout and stderr go to `log_path`.
  ServerProcess(std::vector<std::string> argv, std::string log_path);
  // Stops a running server with stop_signal() (SIGTERM unless set; after 10 s SIGKILL).
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  // Spawns the process; false (and *error) when it cannot be started.
  bool start(std::string* error = nullptr);
  bool running() const { return pid_ > 0; }
  // Still running (reaps it when it has exited).
  bool alive();
  pid_t pid() const { return pid_; }
  const std::string& log_path() const { return log_; }
  std::string log() const;
  // Sends `sig` and waits up to 10 s for the exit.
  void kill(int sig);
  // Exit status (or 128 + signal), -1 on timeout.
  int wait_exit(double timeout_s);
  // The signal of the destructor: SIGKILL for tests that need no clean shutdown.
  void set_stop_signal(int sig) { stop_signal_ = sig; }

 private:
  std::vector<std::string> argv_;
  std::string log_;
  pid_t pid_ = -1;
  int exit_ = -1;
  int stop_signal_;
};

}  // namespace c2g::server
