// Integration tests of the planning service: servers run as child processes (c2g-server), clients here, all on
// loopback in a per-test DDS domain.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include "c2g/protocol/dds.hpp"
#include "service_test_util.hpp"

namespace c2g::test {
namespace {

using S = Status;
constexpr double kPi = 3.14;  // below the joint limit 3.14159265

// White 256 x 256 picture with one black box (rows r0..r1, cols c0..c1) where planar2 at q = (0, 0) lies
// (its tip is at x = 0.95 m, y = 0.5 m, i.e. column 243, row 128).
std::vector<uint8_t> image_with_box_at_q0() {
  auto img = pgm_image(256, 0, 0, 1);
  std::size_t header = img.size() - 256 * 256;
  for (int r = 118; r < 138; ++r) {
    for (int c = 225; c < 250; ++c) img[header + r * 256 + c] = 0;
  }
  return img;
}

WorkspaceUpload box_upload() {
  WorkspaceUpload up;
  up.robot = "planar2";
  up.kind = "image";
  up.name = "box.pgm";
  up.data = image_with_box_at_q0();
  return up;
}

class Service : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<ServerProcess>(std::vector<std::string>{"--status-period", "0.2"});
    server_->start();
    ASSERT_TRUE(server_->running());
    client_ = std::make_unique<Client>(client_options());
    ASSERT_TRUE(client_->connect(20.0)) << client_->last_error() << "\nserver log:\n" << server_->log();
  }
  std::unique_ptr<ServerProcess> server_;
  std::unique_ptr<Client> client_;
};

TEST_F(Service, RoundTrip) {
  auto ws = client_->load_workspace(box_upload());
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  EXPECT_EQ(ws.workspace_id.rfind("ws-", 0), 0u);
  EXPECT_FALSE(ws.cache_hit);
  std::vector<double> start{kPi / 2, 0}, goal{kPi, 0.3};
  auto r = client_->plan(ws.workspace_id, start, {goal}, {});
  ASSERT_EQ(r.status, S::kOk) << r.message;
  ASSERT_EQ(r.results.size(), 1u);
  const auto& g = r.results[0];
  ASSERT_EQ(g.status, S::kOk) << g.message;
  ASSERT_GE(g.trajectory.size(), 2u);
  EXPECT_EQ(g.trajectory.front(), start);
  EXPECT_EQ(g.trajectory.back(), goal);
  EXPECT_TRUE(g.verified);
  EXPECT_GT(g.length, 0.0);
  EXPECT_TRUE(r.cache_hit);
  EXPECT_EQ(r.server_id, ws.server_id);
}

TEST_F(Service, SameUploadIsOneCacheEntryAndStatusCountsIt) {
  auto a = client_->load_workspace(box_upload());
  auto b = client_->load_workspace(box_upload());
  ASSERT_EQ(a.status, S::kOk) << a.message;
  ASSERT_EQ(b.status, S::kOk) << b.message;
  EXPECT_EQ(a.workspace_id, b.workspace_id);
  EXPECT_FALSE(a.cache_hit);
  EXPECT_TRUE(b.cache_hit);
  auto other = box_upload();
  other.data[other.data.size() - 1] = 0;  // one pixel differs
  auto c = client_->load_workspace(other);
  ASSERT_EQ(c.status, S::kOk) << c.message;
  EXPECT_NE(c.workspace_id, a.workspace_id);
  // The status topic (transient local) shows both entries; a client that joins late sees it too.
  Client late(client_options());
  ASSERT_TRUE(late.connect(20.0)) << late.last_error();
  bool seen = false;
  for (int i = 0; i < 50 && !seen; ++i) {
    for (const auto& s : late.servers()) {
      if (s.status.cache.size() == 2 && s.status.cache_hits >= 1 && s.status.cache_misses >= 2) seen = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(seen);
}

// Two failing goals with different statuses: each goal gets its own, and the request reports the first failing
// goal's status (so swapping the two swaps the request's status).
TEST_F(Service, MultiGoal) {
  auto ws = client_->load_workspace(box_upload());
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  const std::vector<double> start{kPi / 2, 0}, in_box{0, 0}, beyond_limit{4.0, 0};
  for (const bool limits_first : {true, false}) {
    std::vector<std::vector<double>> goals{{kPi, 0},
                                           limits_first ? beyond_limit : in_box,
                                           {-kPi / 2, 0},
                                           limits_first ? in_box : beyond_limit,
                                           {2.0, -1.0}};
    auto r = client_->plan(ws.workspace_id, start, goals, {});
    ASSERT_EQ(r.results.size(), goals.size());
    for (std::size_t i = 0; i < goals.size(); ++i) {
      const auto& g = r.results[i];
      if (goals[i] == in_box) {
        EXPECT_EQ(g.status, S::kGoalInCollision) << i << ": " << g.message;
      } else if (goals[i] == beyond_limit) {
        EXPECT_EQ(g.status, S::kOutOfLimits) << i << ": " << g.message;
        EXPECT_NE(g.message.find("limits"), std::string::npos) << g.message;
      } else {
        ASSERT_EQ(g.status, S::kOk) << i << ": " << g.message;
        EXPECT_EQ(g.trajectory.front(), start);
        EXPECT_EQ(g.trajectory.back(), goals[i]);
      }
    }
    EXPECT_EQ(r.status, limits_first ? S::kOutOfLimits : S::kGoalInCollision) << r.message;
    EXPECT_NE(r.message.find("2 of 5"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(limits_first ? "limits" : "collision"), std::string::npos) << r.message;
  }
}

TEST_F(Service, ConcurrentClientsEveryReplyMatched) {
  WorkspaceUpload up = planar_upload(7, 0);  // empty picture: every configuration is free
  auto ws = client_->load_workspace(up);
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  constexpr int kClients = 8, kRequests = 200, kInFlight = 4;
  std::atomic<int> ok{0}, mismatched{0}, failed{0};
  std::vector<std::thread> threads;
  for (int c = 0; c < kClients; ++c) {
    threads.emplace_back([&, c] {
      Client client(client_options());
      if (!client.connect(30.0)) {
        failed += kRequests;
        return;
      }
      std::mt19937 rng(static_cast<unsigned>(c));
      std::uniform_real_distribution<double> u(-3.0, 3.0);
      for (int i = 0; i < kRequests; i += kInFlight) {
        std::vector<std::pair<std::vector<double>, std::future<PlanReply>>> batch;
        for (int k = 0; k < kInFlight; ++k) {
          std::vector<double> start{u(rng), u(rng)}, goal{u(rng), u(rng)};
          batch.emplace_back(goal, client.plan_async(ws.workspace_id, start, {goal}, {}));
        }
        for (auto& [goal, fut] : batch) {
          PlanReply r = fut.get();
          if (r.status != S::kOk || r.results.size() != 1) {
            ++failed;
          } else if (r.results[0].trajectory.back() != goal) {
            ++mismatched;
          } else {
            ++ok;
          }
        }
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(mismatched.load(), 0);
  EXPECT_EQ(failed.load(), 0);
  EXPECT_EQ(ok.load(), kClients * kRequests);
}

// A reply of a few hundred kB (fragmented) reaches its client while other clients are connected and planning, and
// no client receives a reply addressed to another: each client's reply reader is in its own partition.
TEST_F(Service, LargeReplyWithOtherClientsConnected) {
  Client other1(client_options()), other2(client_options());
  ASSERT_TRUE(other1.connect(20.0)) << other1.last_error();
  ASSERT_TRUE(other2.connect(20.0)) << other2.last_error();
  auto ws = client_->load_workspace(planar_upload(9, 0));
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  std::vector<std::vector<double>> goals;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int i = 0; i < 400; ++i) goals.push_back({u(rng), u(rng)});
  PlanParams p;
  p.smooth = false;  // grid paths: many waypoints
  auto r = client_->plan(ws.workspace_id, {0.1, 0.2}, goals, p);
  ASSERT_EQ(r.status, S::kOk) << r.message;
  ASSERT_EQ(r.results.size(), goals.size());
  std::size_t waypoints = 0;
  for (const auto& g : r.results) waypoints += g.trajectory.size();
  EXPECT_GT(waypoints * 2 * sizeof(double), 100u * 1024u);  // the reply really was large
  EXPECT_EQ(r.results.back().trajectory.back(), goals.back());
  // The other clients' own calls are answered; none of them received the large reply (or any other's).
  for (Client* c : {&other1, &other2}) {
    auto mine = c->plan(ws.workspace_id, {0.1, 0.2}, {goals[0]}, p);
    EXPECT_EQ(mine.status, S::kOk) << mine.message;
  }
  EXPECT_EQ(other1.foreign_replies(), 0u);
  EXPECT_EQ(other2.foreign_replies(), 0u);
  EXPECT_EQ(client_->foreign_replies(), 0u);
}

// Workspace loads run on their own worker. With a single planning worker, warm queries that several clients send at
// once keep their latency while a slow load is under way; were the load on the planning pool, every one of them
// would wait seconds behind it.
TEST(ServiceOnePlanningWorker, SlowColdLoadDoesNotStallWarmQueries) {
  ServerProcess server({"--workers", "1", "--status-period", "0.2"});
  {
    // No C-map tables from the disk cache (engine/src/cmap/cmap_table_cache.cpp): the load below must be slow.
    const char* was = std::getenv("C2G_CACHE_DIR");
    const std::string saved = was ? was : "";
    ::setenv("C2G_CACHE_DIR", "none", 1);
    server.start();
    was ? ::setenv("C2G_CACHE_DIR", saved.c_str(), 1) : ::unsetenv("C2G_CACHE_DIR");
  }
  Client client(client_options());
  ASSERT_TRUE(client.connect(20.0)) << client.last_error() << "\nserver log:\n" << server.log();
  ASSERT_EQ(client.servers().size(), 1u);
  EXPECT_EQ(client.servers()[0].status.workers, 2u) << "one planning and one load worker";
  auto warm = client.load_workspace(box_upload());
  ASSERT_EQ(warm.status, S::kOk) << warm.message;
  // 700 x 700 pixels at 1/700 m, a grid geometry the server has not seen: tabulating the fast C-map builder for
  // it takes seconds (grids above half a million voxels use the reference builder instead).
  WorkspaceUpload slow;
  slow.robot = "planar2";
  slow.kind = "image";
  slow.name = "fine.pgm";
  slow.data = pgm_image(700, 5, 4, 60);
  slow.mpp = 1.0 / 700.0;
  constexpr int kClients = 3, kPlans = 10;
  std::vector<std::unique_ptr<Client>> planners;
  for (int c = 0; c < kClients; ++c) {
    planners.push_back(std::make_unique<Client>(client_options()));
    ASSERT_TRUE(planners.back()->connect(20.0)) << planners.back()->last_error();
  }
  Client loader(client_options());
  ASSERT_TRUE(loader.connect(20.0)) << loader.last_error();
  // A short call budget: the test only needs the load to be under way (it ends in a timeout on the client).
  auto pending = std::async(std::launch::async, [&] { return loader.load_workspace(slow, 6.0); });
  std::this_thread::sleep_for(std::chrono::milliseconds(800));  // upload arrived, load under way
  std::vector<std::future<std::pair<int, double>>> runs;        // per client: plans ok, worst round trip
  for (auto& p : planners) {
    runs.push_back(std::async(std::launch::async, [&client = *p, &warm] {
      std::pair<int, double> out{0, 0.0};
      for (int i = 0; i < kPlans; ++i) {
        auto r = client.plan(warm.workspace_id, {kPi / 2, 0}, {{kPi - 0.01 * i, 0.1}}, {});
        out.first += r.status == S::kOk;
        out.second = std::max(out.second, r.round_trip_ms);
      }
      return out;
    }));
  }
  int ok = 0;
  double worst_ms = 0;
  for (auto& f : runs) {
    auto [n, worst] = f.get();
    ok += n;
    worst_ms = std::max(worst_ms, worst);
  }
  const bool load_still_running = pending.wait_for(std::chrono::seconds(0)) == std::future_status::timeout;
  std::printf("%d clients' warm plans during a cold load, one planning worker: worst %.1f ms; load still running: %d\n",
              kClients, worst_ms, load_still_running);
  EXPECT_EQ(ok, kClients * kPlans);
  EXPECT_TRUE(load_still_running) << "the load finished too early to show anything";
  EXPECT_LT(worst_ms, 1000.0);
}

TEST_F(Service, UnknownWorkspace) {
  auto r = client_->plan("ws-0123456789abcdef0123456789abcdef", {0, 0}, {{1, 1}}, {});
  EXPECT_EQ(r.status, S::kUnknownWorkspace);
  EXPECT_NE(r.message.find("not loaded"), std::string::npos) << r.message;
  auto c = client_->cmap("ws-nope");
  EXPECT_EQ(c.status, S::kUnknownWorkspace);
  // The server carries on.
  auto ws = client_->load_workspace(box_upload());
  EXPECT_EQ(ws.status, S::kOk) << ws.message;
}

TEST_F(Service, MalformedRequests) {
  WorkspaceUpload bad = box_upload();
  bad.name = "garbage.png";
  bad.data = std::vector<uint8_t>(1000, 0x42);
  auto r = client_->load_workspace(bad);
  EXPECT_EQ(r.status, S::kBadRequest);
  EXPECT_FALSE(r.message.empty());

  WorkspaceUpload octo = bad;
  octo.kind = "octomap";
  r = client_->load_workspace(octo);
  EXPECT_EQ(r.status, S::kBadRequest) << r.message;

  WorkspaceUpload robot = box_upload();
  robot.robot = "../etc/passwd";
  r = client_->load_workspace(robot);
  EXPECT_EQ(r.status, S::kBadRequest);
  robot.robot = "no_such_robot";
  r = client_->load_workspace(robot);
  EXPECT_EQ(r.status, S::kBadRequest);
  EXPECT_NE(r.message.find("planar2"), std::string::npos) << r.message;  // lists the robots it has

  WorkspaceUpload empty = box_upload();
  empty.data.clear();
  r = client_->load_workspace(empty);
  EXPECT_EQ(r.status, S::kBadRequest);

  auto ws = client_->load_workspace(box_upload());
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  auto p = client_->plan(ws.workspace_id, {0.1}, {{1, 1}}, {});  // wrong joint count
  EXPECT_EQ(p.results.size(), 1u);
  EXPECT_NE(p.status, S::kOk);
  p = client_->plan(ws.workspace_id, {kPi / 2, 0}, {}, {});  // no goal
  EXPECT_EQ(p.status, S::kBadRequest);
  PlanParams unknown;
  unknown.planner = "no-such-planner";
  p = client_->plan(ws.workspace_id, {kPi / 2, 0}, {{kPi, 0}}, unknown);
  EXPECT_EQ(p.status, S::kBadRequest) << p.message;
  p = client_->plan(ws.workspace_id, {0, 0}, {{kPi, 0}}, {});  // start inside the box
  EXPECT_EQ(p.status, S::kStartInCollision) << p.message;
  p = client_->plan(ws.workspace_id, {kPi / 2, 0}, {{kPi, 0}}, {});
  EXPECT_EQ(p.status, S::kOk) << p.message;  // still serving
}

TEST_F(Service, CMapMatchesShape) {
  auto ws = client_->load_workspace(box_upload());
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  auto c = client_->cmap(ws.workspace_id);
  ASSERT_EQ(c.status, S::kOk) << c.message;
  ASSERT_EQ(c.shape, (std::vector<int>{64, 64}));
  ASSERT_EQ(c.cells.size(), 64u * 64u);
  // q = (0, 0) lies in the box: cell (32, 32) is centred at (0.049, 0.049) rad.
  EXPECT_EQ(c.cells[32 * 64 + 32], 1);
  // Arm straight up (q0 = pi/2 is cell 48) is free.
  EXPECT_EQ(c.cells[48 * 64 + 32], 0);
}

// planar2's joint limits as its robot file gives them: {max_velocity, max_acceleration} per joint.
std::vector<std::array<double, 2>> planar2_limits() {
  std::ifstream f(C2G_SOURCE_DIR "/models/robots/planar2.yaml");
  std::stringstream text;
  text << f.rdbuf();
  const std::string s = text.str();
  std::vector<std::array<double, 2>> out;
  const std::regex re(R"(max_velocity:\s*([0-9.]+),\s*max_acceleration:\s*([0-9.]+))");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back({std::stod((*it)[1]), std::stod((*it)[2])});
  return out;
}

// Timing travels both ways: the options reach the planner, the samples come back whole (start and goal exactly, at
// rest, every sample_period), within the scaled limits of the robot file (and by finite differences of the
// samples), and slower at half the velocity.
TEST_F(Service, TimedPlanComesBackWithinTheScaledLimits) {
  const auto limits = planar2_limits();
  ASSERT_EQ(limits.size(), 2u);
  auto ws = client_->load_workspace(box_upload());
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  const std::vector<double> start{kPi / 2, 0}, goal{kPi, 0.3};
  double duration[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    PlanParams p;
    p.timing.enabled = true;
    p.timing.velocity_scaling = k == 0 ? 1.0 : 0.5;
    p.timing.sample_period = 0.02;
    auto r = client_->plan(ws.workspace_id, start, {goal}, p);
    ASSERT_EQ(r.status, S::kOk) << r.message;
    const GoalResult& g = r.results.at(0);
    ASSERT_TRUE(g.timed.has_value());
    const TimedSamples& tr = *g.timed;
    duration[k] = tr.duration;
    ASSERT_GT(tr.t.size(), 2u);
    ASSERT_EQ(tr.q.size(), tr.t.size());
    ASSERT_EQ(tr.qd.size(), tr.t.size());
    ASSERT_EQ(tr.qdd.size(), tr.t.size());
    EXPECT_EQ(tr.t.front(), 0.0);
    EXPECT_DOUBLE_EQ(tr.t.back(), tr.duration);
    EXPECT_EQ(tr.q.front(), start);
    EXPECT_EQ(tr.q.back(), goal);
    EXPECT_EQ(tr.qd.front(), (std::vector<double>{0, 0}));
    EXPECT_EQ(tr.qd.back(), (std::vector<double>{0, 0}));
    EXPECT_GT(g.time_ms.count("timing"), 0u);
    for (std::size_t i = 0; i < tr.t.size(); ++i) {
      ASSERT_EQ(tr.q[i].size(), 2u);
      for (std::size_t j = 0; j < 2; ++j) {
        const double v = limits[j][0] * p.timing.velocity_scaling, a = limits[j][1];
        EXPECT_LE(std::abs(tr.qd[i][j]), v * (1 + 1e-9)) << "sample " << i;
        EXPECT_LE(std::abs(tr.qdd[i][j]), a * (1 + 1e-9)) << "sample " << i;
        if (i > 0) {
          const double dt = tr.t[i] - tr.t[i - 1];
          EXPECT_GT(dt, 0.0);
          EXPECT_LE(dt, p.timing.sample_period * (1 + 1e-9));
          EXPECT_LE(std::abs(tr.q[i][j] - tr.q[i - 1][j]) / dt, v * (1 + 1e-6)) << "sample " << i;
        }
      }
    }
  }
  EXPECT_GT(duration[1], duration[0] * 1.2);

  PlanParams bad;
  bad.timing.enabled = true;
  bad.timing.acceleration_scaling = 1.5;
  auto r = client_->plan(ws.workspace_id, start, {goal}, bad);
  ASSERT_EQ(r.results.size(), 1u);
  EXPECT_EQ(r.results[0].status, S::kBadRequest);
  EXPECT_NE(r.results[0].message.find("acceleration scaling"), std::string::npos) << r.results[0].message;
  EXPECT_FALSE(r.results[0].timed.has_value());
}

// Planner settings travel in the request: a setting changes the plan (RRT-Connect without OMPL's simplifier is
// longer on the same seed), and one the planner does not have is bad_request naming it.
TEST_F(Service, PlannerSettingsTravelAndABadOneIsNamed) {
  auto ws = client_->load_workspace(box_upload());
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  PlanParams p;
  p.planner = "rrtconnect";
  p.smooth = false;
  p.seed = 7;
  double length[2] = {0, 0};
  for (int simplify = 0; simplify < 2; ++simplify) {
    p.settings = {{"simplify", simplify}};
    auto r = client_->plan(ws.workspace_id, {kPi / 2, 0}, {{kPi, 0.3}}, p);
    ASSERT_EQ(r.status, S::kOk) << r.message;
    length[simplify] = r.results.at(0).length;
  }
  EXPECT_GT(length[0], length[1]);
  p.settings = {{"bogus", 1}};
  auto r = client_->plan(ws.workspace_id, {kPi / 2, 0}, {{kPi, 0.3}}, p);
  ASSERT_EQ(r.results.size(), 1u);
  EXPECT_EQ(r.results[0].status, S::kBadRequest);
  EXPECT_NE(r.results[0].message.find("'bogus'"), std::string::npos) << r.results[0].message;
}

// Protocol versions: a server says its own in its status (and the ServiceVersions tests below meet peers built from
// an older IDL).
TEST_F(Service, StatusCarriesTheProtocolVersion) {
  auto servers = client_->servers();
  ASSERT_EQ(servers.size(), 1u);
  EXPECT_EQ(servers[0].status.protocol, dds::kProtocolVersion);
}

// A server announces its time budgets, from which a client without an explicit call timeout sizes its wait.
TEST(ServiceStatus, AServerAnnouncesItsTimeBudgets) {
  ServerProcess server({"--default-timeout", "0.75", "--max-timeout", "4"});
  server.start();
  Client client(client_options());
  ASSERT_TRUE(client.connect(20.0)) << client.last_error();
  const auto servers = client.servers();
  ASSERT_EQ(servers.size(), 1u);
  EXPECT_EQ(servers[0].status.default_timeout_s, 0.75);
  EXPECT_EQ(servers[0].status.max_timeout_s, 4.0);
}

// A peer of protocol 2, built from that version's frozen IDL (old_protocol/): run for `seconds`, its output.
std::string run_old_peer(const char* role, double seconds) {
  const std::string cmd = std::string(C2G_OLD_PEER_BIN) + " " + role + " " + std::to_string(test_domain()) + " " +
                          std::to_string(seconds) + " 2>&1";
  std::string out;
  if (FILE* f = ::popen(cmd.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, f)) out += buf;
    out += "exit " + std::to_string(::pclose(f));
  }
  return out;
}

// Today's client finds only a server built from protocol 2's IDL: it names it (from the hello topic) instead of
// reporting silence, and it does not take the old server's status (a type of another version) for a server.
TEST(ServiceVersions, AClientThatFindsOnlyAnOlderServerNamesIt) {
  auto old_server = std::async(std::launch::async, [] { return run_old_peer("server", 15); });
  Client c(client_options());
  EXPECT_FALSE(c.connect(10.0));  // room for discovery under the load of other tests
  EXPECT_TRUE(c.servers().empty());
  EXPECT_NE(c.last_error().find("v2-server (protocol 2, version 0.0.2-old)"), std::string::npos) << c.last_error();
  EXPECT_NE(c.last_error().find("speaks protocol " + std::to_string(dds::kProtocolVersion)), std::string::npos)
      << c.last_error();
  const std::string out = old_server.get();
  EXPECT_NE(out.find("announced v2-server (protocol 2)"), std::string::npos) << out;
  EXPECT_NE(out.find("exit 0"), std::string::npos) << out;
}

// A client built from protocol 2's IDL against today's server: its requests on the v2 topic reach no one (the
// server neither misreads nor answers them), and the version-free hello topic tells it which protocol the server
// speaks, which is what it needs for its error.
TEST(ServiceVersions, AnOlderClientIsNotAnsweredAndLearnsTheServersVersion) {
  ServerProcess server;
  server.start();
  Client c(client_options());
  ASSERT_TRUE(c.connect(20.0)) << c.last_error();
  const std::string id = c.servers().at(0).status.server_id;
  const double before = c.servers().at(0).status.uptime_s;
  const std::string out = run_old_peer("client", 8);
  EXPECT_NE(out.find("hello " + id + " protocol " + std::to_string(dds::kProtocolVersion)), std::string::npos) << out;
  EXPECT_NE(out.find("requests sent 20"), std::string::npos) << out;
  EXPECT_NE(out.find("v2 status samples 0"), std::string::npos) << out;
  EXPECT_NE(out.find("v2 replies 0"), std::string::npos) << out;
  EXPECT_NE(out.find("verdict: no server speaks protocol 2; found " + id + " (protocol " +
                     std::to_string(dds::kProtocolVersion) + ")"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("exit 0"), std::string::npos) << out;
  // The server took none of them: a status published after the old client's 8 s has no request and no foreign
  // sample.
  std::vector<ServerInfo> servers;
  for (int i = 0; i < 100; ++i) {
    servers = c.servers();
    if (servers.size() == 1 && servers[0].status.uptime_s >= before + 8) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_EQ(servers.size(), 1u);
  ASSERT_GE(servers[0].status.uptime_s, before + 8) << "no status published after the old client ran";
  EXPECT_EQ(servers[0].status.requests, 0u);
  EXPECT_EQ(servers[0].status.foreign, 0u);
}

// A peer that matches the client's request writer and nothing else (a server half discovered, as under loss with
// DDS Security): the client sees the half match stall, tries a new participant once, and says so when the wait ends.
TEST(ServiceConnect, AStalledHalfMatchGetsANewParticipant) {
  ClientOptions o = client_options();
  dds::ParticipantOptions po = o.dds;
  po.name = "c2g-half-server";
  std::string why;
  auto* p = dds::create_participant(po, &why);
  ASSERT_NE(p, nullptr) << why;
  const dds::Topics topics = dds::create_topics(p);
  ASSERT_TRUE(topics.ok());
  auto* sub = p->create_subscriber(eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT);
  ASSERT_NE(sub->create_datareader(topics.request, dds::rpc_reader_qos()), nullptr);
  Client c(o);
  EXPECT_FALSE(c.connect(14.0));  // the stall is called after 8 s without a change; the new participant has 6 s
  EXPECT_NE(c.last_error().find("request readers matched: 1"), std::string::npos) << c.last_error();
  EXPECT_NE(c.last_error().find("a new participant was tried after a half match stalled"), std::string::npos)
      << c.last_error();
  dds::delete_participant(p);
}

// No server at all: after 14 s with nothing matched (as when a participant's secure handshake stalls under loss) the
// client tries a new participant once, and the message says so.
TEST(ServiceConnect, ASilentDiscoveryGetsANewParticipant) {
  ClientOptions o = client_options();
  Client c(o);
  EXPECT_FALSE(c.connect(16.0));
  EXPECT_NE(c.last_error().find("request readers matched: 0, reply writers matched: 0, servers announced: 0"),
            std::string::npos)
      << c.last_error();
  EXPECT_NE(c.last_error().find("a new participant was tried after nothing matched for 14 s"), std::string::npos)
      << c.last_error();
}

// The learned planners through the service: the server attaches models/planar2/ to planar2 workspaces. c2g plans
// every goal (verified, "network" timed: the learned function ran); c2g-raw shares its descent, so c2g was
// repaired wherever c2g-raw stopped, and the descent alone reaches most goals.
TEST_F(Service, LearnedPlannersThroughTheService) {
  auto ws = client_->load_workspace(box_upload());
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  const std::vector<double> start{kPi / 2, 0};
  const std::vector<std::vector<double>> goals{{kPi, 0.3}, {-kPi / 2, 0}, {2.0, -1.0}, {-2.5, 1.0},
                                               {1.0, 2.0}, {-1.0, -2.0},  {2.5, 2.5},  {-0.5, 2.8}};
  PlanParams p;
  p.planner = "c2g";
  const auto full = client_->plan(ws.workspace_id, start, goals, p);
  ASSERT_EQ(full.status, S::kOk) << full.message;
  p.planner = "c2g-raw";
  const auto raw = client_->plan(ws.workspace_id, start, goals, p);
  ASSERT_EQ(full.results.size(), goals.size());
  ASSERT_EQ(raw.results.size(), goals.size());
  int raw_ok = 0;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const auto& g = full.results[i];
    ASSERT_EQ(g.status, S::kOk) << i << ": " << g.message;
    EXPECT_EQ(g.planner, "c2g");
    EXPECT_TRUE(g.verified);
    EXPECT_EQ(g.trajectory.front(), start);
    EXPECT_EQ(g.trajectory.back(), goals[i]);
    EXPECT_EQ(g.time_ms.count("network"), 1u) << i;
    const auto& r = raw.results[i];
    EXPECT_EQ(r.planner, "c2g-raw");
    // c2g repairs every descent that c2g-raw does not complete (and one that checked repair_after_checks steps).
    if (r.status != S::kOk) {
      EXPECT_TRUE(g.repaired) << i << ": " << r.message;
      continue;
    }
    ++raw_ok;
    EXPECT_TRUE(r.verified);
    EXPECT_FALSE(r.repaired);
    EXPECT_EQ(r.trajectory.back(), goals[i]);
  }
  EXPECT_GE(raw_ok, 6) << "c2g-raw reached " << raw_ok << " of " << goals.size() << " goals";
}

TEST_F(Service, DropWorkspaceRemovesItFromTheCache) {
  auto ws = client_->load_workspace(box_upload());
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  const std::vector<double> start{kPi / 2, 0};
  const std::vector<std::vector<double>> goal{{kPi, 0.3}};
  ASSERT_EQ(client_->plan(ws.workspace_id, start, goal).status, S::kOk);
  auto dropped = client_->drop_workspace(ws.workspace_id);
  EXPECT_EQ(dropped.status, S::kOk) << dropped.message;
  // Gone for every client: the dropping one forgot its copy of the upload, so it does not send it again.
  auto p = client_->plan(ws.workspace_id, start, goal);
  EXPECT_EQ(p.status, S::kUnknownWorkspace) << p.message;
  EXPECT_FALSE(p.reloaded);
  EXPECT_EQ(client_->cmap(ws.workspace_id).status, S::kUnknownWorkspace);
  ClientOptions o = client_options();
  o.keep_uploads = false;
  Client other(o);
  ASSERT_TRUE(other.connect(20.0)) << other.last_error();
  EXPECT_EQ(other.plan(ws.workspace_id, start, goal).status, S::kUnknownWorkspace);
  EXPECT_EQ(client_->drop_workspace(ws.workspace_id).status, S::kUnknownWorkspace);
  // The status topic no longer lists it.
  bool listed = true;
  for (int i = 0; i < 40 && listed; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    listed = false;
    for (const auto& s : client_->servers()) {
      for (const auto& e : s.status.cache) listed = listed || e.workspace_id == ws.workspace_id;
    }
  }
  EXPECT_FALSE(listed);
  // Loading it again is a miss (it was removed, not hidden) and it plans again.
  auto again = client_->load_workspace(box_upload());
  ASSERT_EQ(again.status, S::kOk) << again.message;
  EXPECT_EQ(again.workspace_id, ws.workspace_id);
  EXPECT_FALSE(again.cache_hit);
  EXPECT_EQ(client_->plan(ws.workspace_id, start, goal).status, S::kOk);
}

std::string robot_file_text(const std::string& name) {
  std::ifstream f(C2G_SOURCE_DIR "/models/robots/" + name + ".yaml");
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A robot sent as the file's text: the text of one of the server's robot files is that robot (same workspace id,
// its learned model); any other text is a robot of its own (its own id and C-map, no learned model).
TEST_F(Service, InlineRobotYaml) {
  auto named = client_->load_workspace(box_upload());
  ASSERT_EQ(named.status, S::kOk) << named.message;
  WorkspaceUpload same = box_upload();
  same.robot.clear();
  same.robot_yaml = robot_file_text("planar2");
  ASSERT_FALSE(same.robot_yaml.empty());
  auto same_reply = client_->load_workspace(same);
  ASSERT_EQ(same_reply.status, S::kOk) << same_reply.message;
  EXPECT_EQ(same_reply.workspace_id, named.workspace_id);
  EXPECT_TRUE(same_reply.cache_hit);

  WorkspaceUpload longer = same;
  const std::string first_link = "{length: 0.25, radius: 0.015}";
  const auto at = longer.robot_yaml.find(first_link);
  ASSERT_NE(at, std::string::npos) << longer.robot_yaml;
  longer.robot_yaml.replace(at, first_link.size(), "{length: 0.40, radius: 0.015}");
  auto own = client_->load_workspace(longer);
  ASSERT_EQ(own.status, S::kOk) << own.message;
  EXPECT_NE(own.workspace_id, named.workspace_id);
  EXPECT_FALSE(own.cache_hit);
  const auto named_map = client_->cmap(named.workspace_id), own_map = client_->cmap(own.workspace_id);
  ASSERT_EQ(named_map.status, S::kOk) << named_map.message;
  ASSERT_EQ(own_map.status, S::kOk) << own_map.message;
  EXPECT_EQ(own_map.shape, named_map.shape);
  EXPECT_NE(own_map.cells, named_map.cells) << "a longer first link must collide elsewhere";

  const std::vector<double> start{kPi / 2, 0};
  const std::vector<std::vector<double>> goal{{kPi, 0.3}};
  PlanParams learned;
  learned.planner = "c2g";
  EXPECT_EQ(client_->plan(named.workspace_id, start, goal, learned).status, S::kOk);
  EXPECT_EQ(client_->plan(own.workspace_id, start, goal).status, S::kOk);  // astar
  // Not a robot of the server's: the model of its joint count (models/joints-2) serves it.
  auto by_joint_count = client_->plan(own.workspace_id, start, goal, learned);
  ASSERT_EQ(by_joint_count.status, S::kOk) << by_joint_count.message;
  EXPECT_EQ(by_joint_count.results.at(0).planner, "c2g");
  EXPECT_TRUE(by_joint_count.results.at(0).verified);

  WorkspaceUpload broken = same;
  broken.robot_yaml = "kind: planar\nlinks: [{length: 0.25";
  auto bad = client_->load_workspace(broken);
  EXPECT_EQ(bad.status, S::kBadRequest);
  EXPECT_FALSE(bad.message.empty());
}

// The transfer time is printed, not asserted (tests assert no wall-clock times; c2g bench-service measures it).
TEST(ServiceLarge, TenMegabyteUploadIsLoadedThenACacheHit) {
  ServerProcess server({"--status-period", "0.2"});
  server.start();
  Client client(client_options());
  ASSERT_TRUE(client.connect(20.0)) << client.last_error();
  // 3240 x 3240 grey pixels = 10.5 MB at the default 1/256 m per pixel (12.7 m across; the arm reaches a corner
  // of it). At 1/3240 m per pixel the engine's fast C-map builder takes a minute (it tabulates voxels per capsule).
  WorkspaceUpload up;
  up.robot = "planar2";
  up.kind = "image";
  up.name = "big.pgm";
  up.data = pgm_image(3240, 3, 20, 40);
  ASSERT_GT(up.data.size(), 10u * 1000u * 1000u);
  auto r = client.load_workspace(up, 180.0);
  ASSERT_EQ(r.status, S::kOk) << r.message << "\n" << server.log();
  double transfer_ms = r.round_trip_ms - r.server_ms;
  std::printf("10 MB upload: round trip %.1f ms, server %.1f ms (load %.1f ms), transfer %.1f ms\n", r.round_trip_ms,
              r.server_ms, r.load_ms, transfer_ms);
  // The same upload again is a cache hit.
  auto again = client.load_workspace(up, 60.0);
  EXPECT_TRUE(again.cache_hit);
  std::printf("10 MB upload, cached: round trip %.1f ms\n", again.round_trip_ms);
}

TEST(ServiceRestart, ServerKilledAndRestartedWhileClientWaits) {
  auto server = std::make_unique<ServerProcess>(std::vector<std::string>{"--status-period", "0.2"});
  server->start();
  Client client(client_options());
  ASSERT_TRUE(client.connect(20.0)) << client.last_error();
  auto ws = client.load_workspace(box_upload());
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  server->kill(SIGKILL);
  PlanParams p;
  p.call_timeout_s = 40;
  auto fut = client.plan_async(ws.workspace_id, {kPi / 2, 0}, {{kPi, 0}}, p);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  EXPECT_EQ(fut.wait_for(std::chrono::seconds(0)), std::future_status::timeout);  // nobody to answer yet
  auto restarted = std::make_unique<ServerProcess>(std::vector<std::string>{"--status-period", "0.2"});
  restarted->start();
  auto r = fut.get();
  ASSERT_EQ(r.status, S::kOk) << r.message << "\n" << restarted->log();
  EXPECT_TRUE(r.reloaded);  // the new server did not know the workspace: the client re-sent it
  EXPECT_NE(r.server_id, ws.server_id);
  EXPECT_EQ(r.results.at(0).trajectory.back(), (std::vector<double>{kPi, 0}));
}

// Two SIGKILLs while a client lives, with the server restarted each time (a supervisor's restart). The second
// server is spawned while the client's participant exists: it must not inherit the client's Fast DDS lock files.
// It did (Fast DDS opens them without O_CLOEXEC), so its /proc/<pid>/fd named the client's segment and port as its
// own, the clean-up after its SIGKILL removed them, and the third server could neither read the client's requests
// (its segment was gone) nor reach its port (docs/reliability.md, shared memory).
TEST(ServiceRestart, TwoKillsWhileAClientLivesTheThirdServerAnswers) {
  const SharedMemoryOn shm;
  const std::vector<std::string> args = {"--status-period", "0.2"};
  auto server = std::make_unique<ServerProcess>(args);
  server->start();
  Client client(client_options());
  ASSERT_TRUE(client.connect(20.0)) << client.last_error();
  auto ws = client.load_workspace(box_upload());
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  const auto client_files = fastdds_shm_files(::getpid());
  ASSERT_FALSE(client_files.empty()) << "no shared memory in this process";
  std::set<std::string> seen_servers = {ws.server_id};
  for (int restart = 1; restart <= 2; ++restart) {
    server->kill(SIGKILL);
    server = std::make_unique<ServerProcess>(args);
    server->start();
    const std::set<std::string> own(client_files.begin(), client_files.end());
    for (const auto& [fd, file] : fastdds_lock_fds(server->pid()))
      EXPECT_EQ(own.count(file), 0u) << "restart " << restart << ": the server inherited " << fd << " " << file;
    PlanParams p;
    p.call_timeout_s = 20;
    auto r = client.plan(ws.workspace_id, {kPi / 2, 0}, {{kPi, 0}}, p);
    ASSERT_EQ(r.status, S::kOk) << "restart " << restart << ": " << r.message << "\n" << server->log();
    EXPECT_TRUE(r.reloaded);  // a new server: the client re-sent its workspace
    EXPECT_TRUE(seen_servers.insert(r.server_id).second) << r.server_id;
    EXPECT_EQ(r.results.at(0).trajectory.back(), (std::vector<double>{kPi, 0}));
    // The clean-up after the kill removed only the dead server's files.
    for (const auto& f : client_files) EXPECT_TRUE(std::filesystem::exists(f)) << f << " (restart " << restart << ")";
  }
}

TEST(ServiceShutdown, SigtermStopsCleanlyAndClientsNotice) {
  ServerProcess server({"--status-period", "0.2"});
  server.start();
  Client client(client_options());
  ASSERT_TRUE(client.connect(20.0)) << client.last_error();
  ASSERT_EQ(client.servers().size(), 1u);
  server.kill(SIGTERM);
  EXPECT_EQ(server.wait_exit(10.0), 0) << server.log();
  // The goodbye status (accepting = false) removes it from the routing table.
  bool gone = false;
  for (int i = 0; i < 40 && !gone; ++i) {
    gone = client.servers().empty();
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(gone);
  PlanParams one_second;
  one_second.call_timeout_s = 1.0;
  auto r = client.plan("ws-x", {0, 0}, {{1, 1}}, one_second);
  EXPECT_EQ(r.status, S::kTimeout);
}

TEST(ServiceTwoServers, RendezvousHashingSharesTheLoad) {
  ServerProcess a({"--id", "srv-a", "--status-period", "0.2"}), b({"--id", "srv-b", "--status-period", "0.2"});
  a.start();
  b.start();
  Client client(client_options());
  ASSERT_TRUE(client.connect(20.0)) << client.last_error();
  for (int i = 0; i < 100 && client.servers().size() < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(client.servers().size(), 2u);
  std::map<std::string, std::string> served_by;
  std::map<std::string, int> per_server;
  for (int i = 0; i < 12; ++i) {
    auto up = planar_upload(100 + i);
    auto r = client.load_workspace(up);
    ASSERT_EQ(r.status, S::kOk) << r.message;
    EXPECT_EQ(r.server_id, client.route(upload_key(up)));
    served_by[r.workspace_id] = r.server_id;
    ++per_server[r.server_id];
    auto p = client.plan(r.workspace_id, {kPi / 2, 0}, {{kPi / 2 + 0.2, 0.1}}, {});
    EXPECT_EQ(p.server_id, r.server_id);  // the plan goes where the workspace is
    EXPECT_FALSE(p.reloaded);
  }
  EXPECT_EQ(per_server.size(), 2u) << "all 12 workspaces went to one server";
  // Another client routes the same upload to the same server without asking: a cache hit there.
  Client other(client_options());
  ASSERT_TRUE(other.connect(20.0)) << other.last_error();
  for (int i = 0; i < 100 && other.servers().size() < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  auto r = other.load_workspace(planar_upload(100));
  EXPECT_TRUE(r.cache_hit);
  EXPECT_EQ(r.server_id, served_by[r.workspace_id]);
  // Each workspace is cached on exactly one server.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::set<std::string> cached_a, cached_b;
  for (const auto& s : other.servers()) {
    for (const auto& e : s.status.cache) (s.status.server_id == "srv-a" ? cached_a : cached_b).insert(e.workspace_id);
  }
  EXPECT_EQ(cached_a.size() + cached_b.size(), 12u);
  // Requests travel in the chosen server's partition: the other one never receives them.
  for (const auto& s : other.servers()) EXPECT_EQ(s.status.foreign, 0u) << s.status.server_id;
  for (const auto& id : cached_a) EXPECT_EQ(cached_b.count(id), 0u);
}

// A server killed with SIGKILL never deletes its DDS participant, so its shared-memory segment (32 MB) and port
// files would stay in /dev/shm: ServerProcess removes the ones the server owned. A server stopped with SIGTERM and a
// deleted client remove their own. (Port files are reference-counted by every participant that opened them, so a
// port that a killed server had opened to send to, here the client's, stays until its number is reused: 52 kB.)
TEST(ServiceSharedMemory, KilledAndStoppedServersLeaveNoFilesInDevShm) {
  const SharedMemoryOn shm;
  for (const int sig : {SIGTERM, SIGKILL}) {
    ServerProcess server({"--status-period", "0.2"});
    server.start();
    std::vector<std::string> server_files, client_files;
    {
      Client client(client_options());
      ASSERT_TRUE(client.connect(20.0)) << client.last_error();
      auto ws = client.load_workspace(box_upload());  // some traffic through shared memory
      ASSERT_EQ(ws.status, S::kOk) << ws.message;
      ASSERT_EQ(client.plan(ws.workspace_id, {kPi / 2, 0}, {{kPi, 0.3}}).status, S::kOk);
      client_files = fastdds_shm_files(::getpid());
      server_files = fastdds_shm_files(server.pid());
      std::size_t segment_bytes = 0;
      for (const auto& f : server_files) {
        std::error_code ec;
        EXPECT_TRUE(std::filesystem::exists(f)) << f;
        if (f.find("fastrtps_port") == std::string::npos) segment_bytes += std::filesystem::file_size(f, ec);
      }
      EXPECT_GE(server_files.size(), 5u) << "a segment and a port, with their lock files";
      EXPECT_GT(segment_bytes, 1u << 20) << "the server's segment";
      server.kill(sig);
      EXPECT_EQ(server.wait_exit(0), sig == SIGKILL ? 128 + SIGKILL : 0) << server.log();
    }
    for (const auto& f : server_files) EXPECT_FALSE(std::filesystem::exists(f)) << f << " left after signal " << sig;
    EXPECT_FALSE(client_files.empty());
    for (const auto& f : client_files) {
      if (sig == SIGKILL && f.find("fastrtps_port") != std::string::npos) continue;
      EXPECT_FALSE(std::filesystem::exists(f)) << f << " left by a deleted client (signal " << sig << ")";
    }
  }
}

// docs/contract.md, DDS defaults: every UDP socket is bound to 127.0.0.1 (no 0.0.0.0, no multicast group port).
TEST(ServiceLoopback, ServerSocketsAreBoundToLoopbackOnly) {
  ServerProcess server({"--status-period", "0.2"});
  server.start();
  Client client(client_options());
  ASSERT_TRUE(client.connect(20.0)) << client.last_error();
  // inode -> local address from /proc/net/udp (hex "0100007F:port" is 127.0.0.1).
  std::map<std::string, std::string> local_by_inode;
  std::ifstream udp("/proc/net/udp");
  std::string line;
  std::getline(udp, line);  // header
  while (std::getline(udp, line)) {
    std::istringstream is(line);
    std::string sl, local, remote, st, queues, tr, retr, uid, timeout, inode;
    is >> sl >> local >> remote >> st >> queues >> tr >> retr >> uid >> timeout >> inode;
    local_by_inode[inode] = local;
  }
  int sockets = 0;
  for (const auto& e : std::filesystem::directory_iterator("/proc/" + std::to_string(server.pid()) + "/fd")) {
    std::error_code ec;
    std::string target = std::filesystem::read_symlink(e.path(), ec).string();
    if (ec || target.rfind("socket:[", 0) != 0) continue;
    std::string inode = target.substr(8, target.size() - 9);
    auto it = local_by_inode.find(inode);
    if (it == local_by_inode.end()) continue;  // not UDP
    ++sockets;
    EXPECT_EQ(it->second.substr(0, 9), "0100007F:") << "UDP socket bound to " << it->second;
  }
  EXPECT_GT(sockets, 0);
}

}  // namespace
}  // namespace c2g::test
