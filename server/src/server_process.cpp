#include "c2g/server/server_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>

extern char** environ;

namespace c2g::server {

int pick_free_domain() {
  static const int domain = [] {
    const char* env = std::getenv("C2G_DOMAIN_ID");
    if (env && *env) return std::atoi(env);
    std::random_device rd;
    std::mt19937 rng(rd() ^ static_cast<unsigned>(::getpid()));
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const int d = static_cast<int>(1 + rng() % 200);
      const std::string lock = "/tmp/c2g-domain-" + std::to_string(d) + ".lock";
      const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
      if (fd >= 0 && ::flock(fd, LOCK_EX | LOCK_NB) == 0) return d;  // fd stays open: the lock is ours
      if (fd >= 0) ::close(fd);
    }
    return static_cast<int>(1 + rng() % 200);
  }();
  return domain;
}

ServerProcess::ServerProcess(std::vector<std::string> argv, std::string log_path)
    : argv_(std::move(argv)), log_(std::move(log_path)), stop_signal_(SIGTERM) {}

ServerProcess::~ServerProcess() {
  if (pid_ <= 0) return;
  ::kill(pid_, stop_signal_);
  if (wait_exit(10.0) < 0 && pid_ > 0) kill(SIGKILL);
}

bool ServerProcess::start(std::string* error) {
  std::vector<char*> argv;
  for (auto& a : argv_) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  // Nothing else of ours goes to the child. Fast DDS opens its /dev/shm lock files (<port or segment>_el) without
  // O_CLOEXEC, and a child that inherits them shares their flocks: while it lives, the parent's ports and segments
  // look alive to everyone, and /proc/<child>/fd names them as the child's (docs/reliability.md, shared memory).
  posix_spawn_file_actions_addclosefrom_np(&fa, 3);
  const int rc = posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    pid_ = -1;
    if (error) *error = "cannot start " + argv_[0] + ": " + std::strerror(rc);
    return false;
  }
  exit_ = -1;
  return true;
}

bool ServerProcess::alive() { return running() && wait_exit(0) < 0; }

std::string ServerProcess::log() const {
  std::ifstream f(log_);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

void ServerProcess::kill(int sig) {
  if (pid_ <= 0) return;
  ::kill(pid_, sig);
  wait_exit(10.0);
}

int ServerProcess::wait_exit(double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (pid_ > 0) {
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) {
      pid_ = -1;
      exit_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline) return -1;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return exit_;
}

}  // namespace c2g::server
