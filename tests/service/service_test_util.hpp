#pragma once
// Helpers of the service integration tests: servers in child processes (real transports, no intraprocess
// shortcut; c2g/server/server_process.hpp, shared with `c2g bench-service`), a per-test DDS domain, and generated
// workspace images.
#include <signal.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "c2g/client/client.hpp"
#include "c2g/server/server_process.hpp"

namespace c2g::test {

// The fast C-map builder's disk cache of these tests (and the servers they start) goes to a folder under /tmp, not
// the user's ~/.cache/c2g (cmap_table_cache.hpp); a C2G_CACHE_DIR set by the caller wins. Set before main().
inline const bool kTestCacheDirSet = [] {
  const std::string dir = (std::filesystem::temp_directory_path() / "c2g-test-table-cache").string();
  return ::setenv("C2G_CACHE_DIR", dir.c_str(), 0) == 0;
}();

// The test process's DDS domain (server_process.hpp: C2G_DOMAIN_ID, else a free one held for the process).
inline int test_domain() { return server::pick_free_domain(); }

// Fast DDS shared memory in /dev/shm: each participant owns a segment fastrtps_<hex> (32 MB by default) and its
// listening ports fastrtps_port<N> (52 kB, with sem.fastrtps_port<N>_mutex), each with a lock file <name>_el that it
// keeps open and flock()ed while the participant lives. A deleted participant removes its segment; a port file is
// removed by the last participant that closes it (senders open the ports they send to). A process killed with
// SIGKILL closes nothing: its segment and ports stay, and so do the ports it sent to.

// The lock files (<name>_el) process `pid` has open, from /proc/<pid>/fd (so only while it runs). A child that
// inherited descriptors from its parent would list the parent's too (ServerProcess closes them at spawn).
struct LockFd {
  std::string fd;    // /proc/<pid>/fd/<n>
  std::string file;  // /dev/shm/fastrtps_<name>_el
};
constexpr const char* kLockSuffix = "_el";
inline std::vector<LockFd> fastdds_lock_fds(pid_t pid) {
  std::vector<LockFd> out;
  const std::string prefix = "/dev/shm/fastrtps_", lock = kLockSuffix;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/fd", ec)) {
    std::error_code link_ec;
    const std::string target = std::filesystem::read_symlink(e.path(), link_ec).string();
    if (link_ec || target.rfind(prefix, 0) != 0 || target.size() <= prefix.size() + lock.size() ||
        target.compare(target.size() - lock.size(), lock.size(), lock) != 0)
      continue;
    out.push_back({e.path().string(), target});
  }
  return out;
}

// Fast DDS shared memory on for the tests of what it leaves in /dev/shm (C2G_DDS_SHM=1 while this lives: the
// participants made meanwhile, servers spawned meanwhile included). Off by default (dds_options.hpp).
class SharedMemoryOn {
 public:
  SharedMemoryOn() {
    if (const char* v = std::getenv("C2G_DDS_SHM")) before_ = v;
    ::setenv("C2G_DDS_SHM", "1", 1);
  }
  ~SharedMemoryOn() {
    if (before_.empty())
      ::unsetenv("C2G_DDS_SHM");
    else
      ::setenv("C2G_DDS_SHM", before_.c_str(), 1);
  }
  SharedMemoryOn(const SharedMemoryOn&) = delete;
  SharedMemoryOn& operator=(const SharedMemoryOn&) = delete;

 private:
  std::string before_;
};

// The files process `pid` owns: those of the lock files it flock()ed itself. /proc/locks names the process that
// took a lock, so a descriptor inherited from another process (which shares that process's lock) does not count:
// removing such files would delete a live participant's segment and ports.
inline std::vector<std::string> fastdds_shm_files(pid_t pid) {
  std::set<std::string> locked;  // "dev:inode" as /proc/locks prints them (hex major:minor:inode)
  std::ifstream locks("/proc/locks");
  for (std::string line; std::getline(locks, line);) {
    std::istringstream is(line);
    std::string id, kind, advisory, mode, owner, where;
    if (is >> id >> kind >> advisory >> mode >> owner >> where && kind == "FLOCK" && owner == std::to_string(pid))
      locked.insert(where);
  }
  std::vector<std::string> out;
  const std::string shm = "/dev/shm/";
  for (const auto& [fd, target] : fastdds_lock_fds(pid)) {
    struct stat st {};
    if (::stat(fd.c_str(), &st) != 0) continue;
    char where[64];
    std::snprintf(where, sizeof where, "%02x:%02x:%lu", major(st.st_dev), minor(st.st_dev),
                  static_cast<unsigned long>(st.st_ino));
    if (locked.count(where) == 0) continue;
    const std::string segment = target.substr(0, target.size() - std::string(kLockSuffix).size());
    out.push_back(segment);
    out.push_back(target);
    const std::string name = segment.substr(shm.size());
    if (name.rfind("fastrtps_port", 0) == 0) out.push_back(shm + "sem." + name + "_mutex");
  }
  return out;
}

// The port files process `pid` has mapped: its own and those of the participants it sends to.
inline std::vector<std::string> fastdds_ports_mapped(pid_t pid) {
  std::vector<std::string> out;
  std::ifstream maps("/proc/" + std::to_string(pid) + "/maps");
  for (std::string line; std::getline(maps, line);) {
    const auto at = line.find("/dev/shm/fastrtps_port");
    if (at == std::string::npos) continue;
    const std::string path = line.substr(at);
    if (std::find(out.begin(), out.end(), path) == out.end()) out.push_back(path);
  }
  return out;
}

// Ports that a killed server had opened to send to: their listeners still use them, so they are removed when this
// process exits, each one whose listener has gone by then (its lock file is gone).
inline void remove_at_exit_once_unused(const std::vector<std::string>& ports) {
  static std::vector<std::string> pending;
  static bool registered = false;
  for (const auto& p : ports) {
    if (std::find(pending.begin(), pending.end(), p) == pending.end()) pending.push_back(p);
  }
  if (registered) return;
  registered = true;
  std::atexit([] {
    for (const auto& p : pending) {
      std::error_code ec;
      if (std::filesystem::exists(p + "_el", ec)) continue;
      ::unlink(p.c_str());
      const auto slash = p.rfind('/');
      ::unlink((p.substr(0, slash + 1) + "sem." + p.substr(slash + 1) + "_mutex").c_str());
    }
  });
}

// A c2g-server child process on the test domain with the shipped robots and models; SIGKILL in the destructor if
// still running, and the shared memory of a server that died by a signal is removed. C2G_TEST_SERVER_BIN, when set,
// names another server binary to test (e.g. a deliberately broken build, to see a test fail).
class ServerProcess : public server::ServerProcess {
 public:
  explicit ServerProcess(std::vector<std::string> extra = {}) : server::ServerProcess(args(extra), next_log()) {
    set_stop_signal(SIGKILL);
  }
  ~ServerProcess() { kill(SIGKILL); }
  void start() { server::ServerProcess::start(); }
  // Sends `sig` and waits for the exit; after a death by signal, removes the Fast DDS files the server owned and,
  // at exit, the ports it sent to.
  void kill(int sig) {
    if (!running()) return;
    // While it runs: afterwards /proc no longer says which files are its own.
    const auto owned = fastdds_shm_files(pid());
    const auto mapped = fastdds_ports_mapped(pid());
    server::ServerProcess::kill(sig);
    if (running() || wait_exit(0) < 128) return;  // still running, or exited by itself (and cleaned up)
    for (const auto& f : owned) ::unlink(f.c_str());
    remove_at_exit_once_unused(mapped);
  }

 private:
  static std::vector<std::string> args(const std::vector<std::string>& extra) {
    const char* bin = std::getenv("C2G_TEST_SERVER_BIN");
    std::vector<std::string> a = {bin && *bin ? bin : C2G_SERVER_BIN,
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
