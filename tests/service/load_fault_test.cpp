// Load and faults on loopback, bounded in count: C clients x N requests each (loads, plans of 1 and 10 goals, bad
// requests, drops) against c2g-server child processes.
//   KillAndRestart: one server, SIGKILLed and restarted (after 1 s) three times during the run (at 1/4, 1/2 and
//     3/4 of the requests, each once the server before has answered and outlived a participant lease); clients
//     recover by themselves (resends, re-uploads on "unknown workspace"). Each client's last tenth of requests
//     waits until the faults are over, so that they fall inside the run.
//   TwoServersOneKilled: two servers, one SIGKILLed at 1/3 of the requests; the other takes its load.
// Every reply is checked against its request: 0 lost (no timeouts), 0 crossed (a plan's trajectories start at its
// own start, unique per request, and end at its own goals; a load's id is its own upload's; a drop echoes its id),
// every status the expected one (bad requests get bad_request, unknown ids unknown_workspace).
//
// Short form (ctest, scripts/test.sh): 16 x 50. Long form (README): C2G_LOAD_REQUESTS=1000 with a report file:
//   C2G_LOAD_REQUESTS=1000 C2G_LOAD_REPORT=load.md nice -n 10 build/tests/service/load_fault_test
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "service_test_util.hpp"

namespace c2g::test {
namespace {

using S = Status;
using Clock = std::chrono::steady_clock;

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::atoi(v) : fallback;
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// planar2's reach is 0.45 m around the centre of the 1 m picture: a black pixel in its top row is out of reach,
// so every configuration is free (every plan is ok) while each pixel makes a workspace of its own.
WorkspaceUpload marked_upload(int mark) {
  WorkspaceUpload up;
  up.robot = "planar2";
  up.kind = "image";
  up.name = "load-" + std::to_string(mark) + ".pgm";
  up.data = pgm_image(256, 0, 0, 1);
  up.data[up.data.size() - 256 * 256 + static_cast<std::size_t>(mark)] = 0;
  return up;
}

enum class Op { kLoad, kPlan1, kPlan10, kBadNoGoal, kBadPlanner, kBadTimeout, kBadLoad, kUnknownWs, kDrop };
const char* op_name(Op o) {
  switch (o) {
    case Op::kLoad:
      return "load";
    case Op::kPlan1:
      return "plan-1";
    case Op::kPlan10:
      return "plan-10";
    case Op::kBadNoGoal:
      return "bad-no-goal";
    case Op::kBadPlanner:
      return "bad-planner";
    case Op::kBadTimeout:
      return "bad-timeout";
    case Op::kBadLoad:
      return "bad-load";
    case Op::kUnknownWs:
      return "unknown-ws";
    case Op::kDrop:
      return "drop";
  }
  return "?";
}

// The mix: 45% plans of 1 goal, 15% of 10 goals, 12% loads, 8% drops, 20% bad requests of five kinds.
Op draw_op(std::mt19937& rng) {
  const int r = static_cast<int>(rng() % 100);
  if (r < 45) return Op::kPlan1;
  if (r < 60) return Op::kPlan10;
  if (r < 72) return Op::kLoad;
  if (r < 80) return Op::kDrop;
  static const Op bad[] = {Op::kBadNoGoal, Op::kBadPlanner, Op::kBadTimeout, Op::kBadLoad, Op::kUnknownWs};
  return bad[r % 5];
}

// What the whole run saw; guarded by mu.
struct Tally {
  std::mutex mu;
  std::atomic<int> done{0};
  // Set once the faults are over: each client's last tenth waits for it, so that the faults fall inside the run.
  std::atomic<bool> faults_done{false};
  std::atomic<int> extra{0};  // requests made while waiting for the faults to end, beyond clients x N
  int lost = 0, crossed = 0, wrong_status = 0, reloaded = 0;
  std::map<std::string, int> statuses;   // "op status" -> count
  std::map<std::string, int> by_server;  // server id -> replies
  std::vector<std::string> problems;     // the first few, for the failure message
  // Per server id: first and last time (since the run began) one of its replies was taken.
  std::map<std::string, std::pair<double, double>> seen;
  void problem(int* counter, const std::string& what) {
    ++*counter;
    if (problems.size() < 20) problems.push_back(what);
  }
};

// One client's run: its own workspaces (3 slots), requests drawn from its own seed; every reply checked.
void client_run(int c, int n, ClientOptions o, Tally* t, Clock::time_point t0) {
  o.busy_retry_s = 20;
  o.request_timeout_s = 60;
  Client client(o);
  if (!client.connect(60.0)) {
    std::lock_guard<std::mutex> lk(t->mu);
    t->problem(&t->lost, "client " + std::to_string(c) + " cannot connect: " + client.last_error());
    return;
  }
  std::mt19937 rng(1000u + static_cast<unsigned>(c));
  constexpr int kSlots = 3;
  std::string expected_id[kSlots];  // the id each slot's upload got first: every later load must get the same
  bool loaded[kSlots] = {false, false, false};
  auto upload = [c](int slot) { return marked_upload(1 + c * kSlots + slot); };
  auto one = [&](int i) {
    Op op = i < kSlots ? Op::kLoad : draw_op(rng);
    const int slot = i < kSlots ? i : static_cast<int>(rng() % kSlots);
    if ((op == Op::kPlan1 || op == Op::kPlan10 || op == Op::kDrop || op == Op::kBadPlanner || op == Op::kBadTimeout ||
         op == Op::kBadNoGoal) &&
        !loaded[slot])
      op = Op::kLoad;  // dropped before: load it again first
    // A start unique to this client and request: a reply to anyone else's request cannot match it.
    const std::vector<double> start = {-2.5 + 0.3 * c + 0.0001 * (i % 997), -1.0 + 0.002 * (i / 997)};
    std::vector<std::vector<double>> goals;
    for (int g = 0; g < (op == Op::kPlan10 ? 10 : 1); ++g) goals.push_back({2.8 - 0.05 * g, 0.5 + 0.01 * c});
    std::string status, server, err;
    bool reload = false, lost = false, cross = false, wrong = false;
    auto expect = [&](S got, std::initializer_list<S> want, const std::string& message) {
      status = to_string(got);
      if (got == S::kTimeout) {
        lost = true;
      } else if (std::find(want.begin(), want.end(), got) == want.end()) {
        wrong = true;
      }
      if (lost || wrong) err = std::string(op_name(op)) + " got " + status + ": " + message;
    };
    switch (op) {
      case Op::kLoad:
      case Op::kBadLoad: {
        WorkspaceUpload up = upload(slot);
        if (op == Op::kBadLoad) up.data.assign(500, static_cast<uint8_t>(0x40 + c));
        const LoadReply r = client.load_workspace(up);
        server = r.server_id;
        if (op == Op::kBadLoad) {
          expect(r.status, {S::kBadRequest}, r.message);
          break;
        }
        expect(r.status, {S::kOk}, r.message);
        if (r.status == S::kOk) {
          if (expected_id[slot].empty()) expected_id[slot] = r.workspace_id;
          cross = r.workspace_id != expected_id[slot];
          loaded[slot] = true;
        }
        break;
      }
      case Op::kPlan1:
      case Op::kPlan10:
      case Op::kBadNoGoal:
      case Op::kBadPlanner:
      case Op::kBadTimeout:
      case Op::kUnknownWs: {
        PlanParams p;
        p.planner = op == Op::kBadPlanner ? "no-such-planner" : "astar";
        if (op == Op::kBadTimeout) p.timeout_s = -1;
        if (op == Op::kBadNoGoal) goals.clear();
        // An id of the right form that nobody loaded (never kept by this client, so no re-upload).
        const std::string ws =
            op == Op::kUnknownWs ? "ws-" + std::string(28, '0') + std::to_string(1000 + c) : expected_id[slot];
        const PlanReply r = client.plan(ws, start, goals, p);
        server = r.server_id;
        reload = r.reloaded;
        if (op == Op::kUnknownWs) {
          expect(r.status, {S::kUnknownWorkspace}, r.message);
        } else if (op == Op::kPlan1 || op == Op::kPlan10) {
          expect(r.status, {S::kOk}, r.message);
        } else {
          expect(r.status, {S::kBadRequest}, r.message);
        }
        // Crossed: a plan's results are for other goals or another start; a refusal carries goal results.
        if (r.status == S::kOk) {
          cross = r.results.size() != goals.size();
          for (std::size_t g = 0; !cross && g < r.results.size(); ++g) {
            const auto& tr = r.results[g].trajectory;
            cross = tr.empty() || tr.front() != start || tr.back() != goals[g];
          }
        } else if (op == Op::kUnknownWs || op == Op::kBadNoGoal || op == Op::kBadTimeout) {
          cross = !r.results.empty();
        } else if (op == Op::kBadPlanner) {
          cross = r.results.size() != goals.size();
        }
        break;
      }
      case Op::kDrop: {
        const LoadReply r = client.drop_workspace(expected_id[slot]);
        server = r.server_id;
        // Unknown is right too when the server that had it was killed meanwhile.
        expect(r.status, {S::kOk, S::kUnknownWorkspace}, r.message);
        if (r.status != S::kTimeout) cross = r.workspace_id != expected_id[slot];
        loaded[slot] = false;
        break;
      }
    }
    const double at = seconds_since(t0);
    std::lock_guard<std::mutex> lk(t->mu);
    ++t->statuses[std::string(op_name(op)) + " " + status];
    if (!server.empty()) {
      ++t->by_server[server];
      auto it = t->seen.find(server);
      if (it == t->seen.end()) {
        t->seen[server] = {at, at};
      } else {
        it->second.second = at;
      }
    }
    if (reload) ++t->reloaded;
    const std::string who = "client " + std::to_string(c) + " request " + std::to_string(i) + ": ";
    if (lost) t->problem(&t->lost, who + err);
    if (wrong) t->problem(&t->wrong_status, who + err);
    if (cross) t->problem(&t->crossed, who + op_name(op) + " reply does not match its request");
    if (++t->done % 200 == 0) std::fprintf(stderr, "load_fault_test: %d requests done at %.1f s\n", t->done.load(), at);
  };
  int extra = 0;
  for (int i = 0; i < n; ++i) {
    // Before its last tenth, a client keeps making requests (drawn the same way, 10 a second, at most 20 n, 300 s)
    // until the faults are over, so that they fall inside the run and the servers see traffic while they happen.
    if (i == n - n / 10) {
      const auto w0 = Clock::now();
      while (!t->faults_done && extra < 20 * n && seconds_since(w0) < 300) {
        one(n + extra++);
        std::this_thread::sleep_for(std::chrono::milliseconds(100));  // traffic, not a flood
      }
    }
    one(i);
  }
  t->extra += extra;
}

// Runs `clients` clients to completion (each bounded by its request count); the wall time in seconds.
double run_clients(int clients, int n, Tally* t, Clock::time_point t0) {
  std::vector<std::thread> threads;
  for (int c = 0; c < clients; ++c) threads.emplace_back(client_run, c, n, client_options(), t, t0);
  for (auto& th : threads) th.join();
  return seconds_since(t0);
}

// Waits (bounded) until `done` requests have completed; false when the clients stalled for 120 s.
bool wait_progress(const Tally& t, int done) {
  int last = t.done.load();
  auto since = Clock::now();
  while (t.done.load() < done) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (t.done.load() != last) {
      last = t.done.load();
      since = Clock::now();
    } else if (seconds_since(since) > 120) {
      return false;
    }
  }
  return true;
}

// Waits (bounded: 120 s) until the server with process id `pid` has answered a request and 7 s (more than the
// participant lease) have passed since its first answer.
bool wait_answered(Tally& t, int pid) {
  const std::string suffix = "-" + std::to_string(pid);
  const auto t0 = Clock::now();
  bool first = false;
  while (seconds_since(t0) < 120) {
    {
      std::lock_guard<std::mutex> lk(t.mu);
      for (const auto& [id, span] : t.seen) {
        if (id.size() > suffix.size() && id.compare(id.size() - suffix.size(), suffix.size(), suffix) == 0)
          first = true;
      }
    }
    if (first) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!first) return false;
  std::this_thread::sleep_for(std::chrono::seconds(7));
  return true;
}

std::string summary(const std::string& title, int clients, int n, const Tally& t, double wall_s) {
  std::ostringstream os;
  const int total = t.done.load();
  os << title << ": " << clients << " clients x " << n << " requests + " << t.extra.load()
     << " while the faults went on = " << total << " in " << wall_s << " s (" << total / wall_s << " requests/s); lost "
     << t.lost << ", crossed " << t.crossed << ", wrong status " << t.wrong_status
     << ", plans re-uploaded after a restart " << t.reloaded << "\n  statuses:";
  for (const auto& [k, v] : t.statuses) os << " [" << k << "] " << v;
  os << "\n  replies by server:";
  for (const auto& [k, v] : t.by_server) os << " " << k << " " << v;
  os << "\n";
  for (const auto& p : t.problems) os << "  problem: " << p << "\n";
  return os.str();
}

void report(const std::string& text) {
  std::printf("%s", text.c_str());
  if (const char* path = std::getenv("C2G_LOAD_REPORT")) std::ofstream(path, std::ios::app) << text;
}

const int kClients = env_int("C2G_LOAD_CLIENTS", 16);
const int kRequests = env_int("C2G_LOAD_REQUESTS", 50);

// The default transport, loopback UDP; C2G_LOAD_SHM=1 adds Fast DDS shared memory (C2G_DDS_SHM=1, inherited by the
// servers). With Fast DDS 2.9.1's shared memory a server SIGKILLed while its listener was processing a message is
// never seen as dead by the clients' port watchdog, so they keep writing to its old port, and the next server that
// takes the same port number gets nothing from them (3 of 9 runs of the short form, 2026-12-17;
// docs/reliability.md): why shared memory is off by default.
void shared_memory_if_asked() {
  if (env_int("C2G_LOAD_SHM", 0) == 1) ::setenv("C2G_DDS_SHM", "1", 1);
}

std::vector<std::string> server_args() { return {"--status-period", "0.2"}; }

TEST(LoadFault, KillAndRestartThreeTimes) {
  shared_memory_if_asked();
  auto server = std::make_unique<ServerProcess>(server_args());
  server->start();
  ASSERT_TRUE(server->running());
  Tally t;
  const auto t0 = Clock::now();
  const int total = kClients * kRequests;
  std::thread runner;
  double wall_s = 0;
  runner = std::thread([&] { wall_s = run_clients(kClients, kRequests, &t, t0); });
  std::vector<double> kill_at;
  std::vector<std::string> restarted_ids;
  for (int k = 1; k <= 3; ++k) {
    // The next kill once the run has progressed and the current server has answered: a crash loop faster than
    // the participant lease (6 s) is not what this tests.
    if (!wait_progress(t, total * k / 4) || !wait_answered(t, server->pid())) break;
    kill_at.push_back(seconds_since(t0));
    server->kill(SIGKILL);
    std::this_thread::sleep_for(std::chrono::seconds(1));  // a supervisor's restart delay
    server = std::make_unique<ServerProcess>(server_args());
    server->start();
  }
  t.faults_done = true;
  runner.join();
  std::ostringstream os;
  os << summary("kill and restart", kClients, kRequests, t, wall_s);
  // Recovery: from each kill to the first reply of the next server (servers in the order they first answered).
  std::vector<std::pair<double, double>> spans;
  for (const auto& [id, span] : t.seen) spans.push_back(span);
  std::sort(spans.begin(), spans.end());
  os << "  kills: " << kill_at.size() << "; recovery (kill to the next server's first reply):";
  for (std::size_t k = 0; k < kill_at.size() && k + 1 < spans.size(); ++k)
    os << " " << spans[k + 1].first - kill_at[k] << " s";
  os << "\n";
  report(os.str());
  EXPECT_EQ(kill_at.size(), 3u) << "the run stalled before all three kills";
  EXPECT_EQ(t.done.load(), total + t.extra.load());
  EXPECT_EQ(t.lost, 0);
  EXPECT_EQ(t.crossed, 0);
  EXPECT_EQ(t.wrong_status, 0);
  EXPECT_EQ(t.seen.size(), 4u) << "every one of the four servers should have answered";
  EXPECT_GT(t.reloaded, 0) << "no plan needed a re-upload: the restarts did not reach the clients";
}

TEST(LoadFault, TwoServersOneKilledTheOtherTakesItsLoad) {
  shared_memory_if_asked();
  auto a = std::make_unique<ServerProcess>(server_args());
  ServerProcess b(server_args());
  a->start();
  b.start();
  ASSERT_TRUE(a->running() && b.running());
  {  // both announced before the clients start, so that both get load
    Client probe(client_options());
    ASSERT_TRUE(probe.connect(30.0)) << probe.last_error();
    for (int i = 0; i < 300 && probe.servers().size() < 2; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_EQ(probe.servers().size(), 2u);
  }
  Tally t;
  const auto t0 = Clock::now();
  const int n = std::max(10, kRequests / 2), total = kClients * n;
  double wall_s = 0;
  std::thread runner([&] { wall_s = run_clients(kClients, n, &t, t0); });
  const bool progressed = wait_progress(t, total / 3);
  // Kill the busier one: its clients must move over to the other. The counts are taken once it is dead.
  std::string killed, other;
  {
    std::lock_guard<std::mutex> lk(t.mu);
    for (const auto& [id, count] : t.by_server) {
      if (killed.empty() || count > t.by_server[killed]) killed = id;
    }
    for (const auto& [id, count] : t.by_server) {
      if (id != killed) other = id;
    }
  }
  const std::string a_suffix = "-" + std::to_string(a->pid());
  const bool kill_a = killed.size() > a_suffix.size() &&
                      killed.compare(killed.size() - a_suffix.size(), a_suffix.size(), a_suffix) == 0;
  if (kill_a) {
    a->kill(SIGKILL);
  } else {
    b.kill(SIGKILL);
  }
  t.faults_done = true;
  int done_at_kill = 0, killed_at_kill = 0, other_at_kill = 0;
  {
    std::lock_guard<std::mutex> lk(t.mu);
    done_at_kill = t.done.load();
    killed_at_kill = t.by_server[killed];
    other_at_kill = other.empty() ? 0 : t.by_server[other];
  }
  runner.join();
  const int killed_after = t.by_server[killed] - killed_at_kill, other_after = t.by_server[other] - other_at_kill;
  std::ostringstream os;
  os << summary("two servers, one killed", kClients, n, t, wall_s);
  os << "  killed " << killed << " after " << done_at_kill << " requests; afterwards it answered " << killed_after
     << " (in flight at the kill), the other " << other_after << "\n";
  report(os.str());
  EXPECT_TRUE(progressed);
  EXPECT_EQ(t.done.load(), total + t.extra.load());
  EXPECT_EQ(t.lost, 0);
  EXPECT_EQ(t.crossed, 0);
  EXPECT_EQ(t.wrong_status, 0);
  ASSERT_EQ(t.by_server.size(), 2u) << "both servers should have answered before the kill";
  EXPECT_GT(killed_at_kill, 0);
  EXPECT_GT(other_at_kill, 0);
  // Replies taken after the kill that the killed server had sent before it: at most one per client.
  EXPECT_LE(killed_after, kClients);
  EXPECT_GE(other_after, total - done_at_kill - kClients);
}

}  // namespace
}  // namespace c2g::test
