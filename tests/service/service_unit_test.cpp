// Unit tests of the service pieces that need no DDS traffic: cache, ids, routing, status names, config.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "c2g/client/client.hpp"
#include "c2g/common/status.hpp"
#include "c2g/protocol/content_hash.hpp"
#include "c2g/protocol/dds.hpp"
#include "c2g/protocol/wire.hpp"
#include "c2g/server/config.hpp"
#include "c2g/server/engine_protocol.hpp"
#include "c2g/server/workspace_cache.hpp"
#include "reply_cache.hpp"

namespace c2g {
namespace {

std::shared_ptr<server::CachedWorkspace> entry(const std::string& id, std::size_t bytes) {
  auto e = std::make_shared<server::CachedWorkspace>();
  e->id = id;
  e->bytes = bytes;
  return e;
}

TEST(WorkspaceCache, EvictsLeastRecentlyUsedByBytes) {
  server::WorkspaceCache cache(100);
  cache.put(entry("a", 40));
  cache.put(entry("b", 40));
  ASSERT_TRUE(cache.get("a"));  // a is now the most recent
  auto evicted = cache.put(entry("c", 40));
  ASSERT_EQ(evicted, std::vector<std::string>{"b"});
  EXPECT_TRUE(cache.peek("a"));
  EXPECT_FALSE(cache.peek("b"));
  EXPECT_FALSE(cache.get("b"));
  auto s = cache.stats();
  EXPECT_EQ(s.hits, 1u);
  EXPECT_EQ(s.misses, 1u);
  EXPECT_EQ(s.evictions, 1u);
  EXPECT_EQ(s.bytes, 80u);
  ASSERT_EQ(s.entries.size(), 2u);
  EXPECT_EQ(s.entries[0].id, "c");
}

TEST(WorkspaceCache, OversizedEntryIsKeptAloneAndResizeEvicts) {
  server::WorkspaceCache cache(100);
  cache.put(entry("a", 30));
  cache.put(entry("b", 30));
  auto evicted = cache.put(entry("huge", 500));
  EXPECT_EQ(evicted.size(), 2u);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_TRUE(cache.peek("huge"));
  cache.put(entry("small", 10));  // evicts huge (least recent), keeps the new one
  EXPECT_FALSE(cache.peek("huge"));
  cache.put(entry("x", 10));
  evicted = cache.resize("small", 95);
  EXPECT_EQ(evicted, std::vector<std::string>{"x"});
  EXPECT_EQ(cache.stats().bytes, 95u);
}

// Re-sent requests: the first is new, a resend while it runs is in progress, a resend after it is answered gets the
// kept reply; only the last `capacity` kept answers stay, and one not kept (busy, C-map) gets a new chance.
TEST(ReplyCache, NewInProgressAnsweredAndBounded) {
  server::ReplyCache<std::string> cache(2);
  using Seen = server::ReplyCache<std::string>::Seen;
  std::shared_ptr<const std::string> r;
  const std::string a = cache.key("alice", 1), b = cache.key("alice", 2), c = cache.key("bob", 1);
  EXPECT_NE(a, c);
  EXPECT_EQ(cache.begin(a, &r), Seen::kNew);
  EXPECT_EQ(cache.begin(a, &r), Seen::kInProgress);
  cache.finish(a, std::make_shared<const std::string>("reply a"), true);
  ASSERT_EQ(cache.begin(a, &r), Seen::kAnswered);
  EXPECT_EQ(*r, "reply a");
  EXPECT_EQ(cache.begin(b, &r), Seen::kNew);
  cache.finish(b, std::make_shared<const std::string>("busy"), false);
  EXPECT_EQ(cache.begin(b, &r), Seen::kNew);  // not kept: planned again
  cache.finish(b, std::make_shared<const std::string>("reply b"), true);
  EXPECT_EQ(cache.begin(c, &r), Seen::kNew);
  cache.finish(c, std::make_shared<const std::string>("reply c"), true);
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.begin(a, &r), Seen::kNew);  // the oldest answer went
  EXPECT_EQ(cache.begin(c, &r), Seen::kAnswered);
  EXPECT_EQ(*r, "reply c");
}

// The one status list (c2g/params/status.hpp) is docs/contract.md's table, row for row, and each status crosses the
// wire as itself; a value a newer peer might send reads as internal_error.
TEST(Statuses, TheContractTableIsTheListAndEveryStatusTravels) {
  std::ifstream f(std::string(C2G_SOURCE_DIR) + "/docs/contract.md");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string doc = ss.str();
  const auto a = doc.find("### Statuses");
  ASSERT_NE(a, std::string::npos);
  std::vector<std::pair<std::string, std::string>> rows;  // name, wire enumerator
  std::istringstream table(doc.substr(a, doc.find("\n\n", doc.find("| name |", a)) - a));
  for (std::string line; std::getline(table, line);) {
    const auto n0 = line.find("| `"), n1 = line.find("` |"), w0 = line.find("| `", n1), w1 = line.find("` |", w0 + 3);
    if (n0 != 0 || n1 == std::string::npos || w0 == std::string::npos || w1 == std::string::npos) continue;
    rows.emplace_back(line.substr(3, n1 - 3), line.substr(w0 + 3, w1 - w0 - 3));
  }
  ASSERT_EQ(rows.size(), kStatusCount) << "docs/contract.md's status table has another number of rows";
  for (std::size_t i = 0; i < kStatusCount; ++i) {
    const auto s = static_cast<Status>(i);
    EXPECT_EQ(rows[i].first, to_string(s)) << "row " << i;
    EXPECT_EQ(
        rows[i].second, "STATUS_" +
                            [&] {
                              std::string up = to_string(s);
                              for (char& c : up) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
                              return up;
                            }())
        << "row " << i;
    Status back = Status::kOk;
    ASSERT_TRUE(status_from_string(rows[i].first, &back));
    EXPECT_EQ(back, s);
    EXPECT_EQ(wire::from_wire(wire::to_wire(s)), s);
  }
  EXPECT_EQ(wire::from_wire(static_cast<msg::Status>(kStatusCount)), Status::kInternalError);
  EXPECT_STREQ(to_string(static_cast<Status>(kStatusCount)), "internal_error");
  Status untouched = Status::kBusy;
  EXPECT_FALSE(status_from_string("OK", &untouched));
  EXPECT_EQ(untouched, Status::kBusy);
}

// Known SHA-256 vectors (FIPS 180-2) through OpenSSL.
TEST(Sha256, KnownVectors) {
  EXPECT_EQ(sha256_hex("", 0), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc", 3), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  const std::string million(1000000, 'a');
  EXPECT_EQ(sha256_hex(million.data(), million.size()),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Routing, RendezvousIsStableAndBalanced) {
  std::vector<std::string> servers{"s1", "s2", "s3"};
  std::map<std::string, int> count;
  int moved = 0;
  for (int k = 0; k < 3000; ++k) {
    std::string key = "ws-" + std::to_string(k);
    auto pick = [&](const std::vector<std::string>& ss) {
      std::string best;
      uint64_t bs = 0;
      for (const auto& s : ss) {
        uint64_t v = dds::rendezvous_score(s, key);
        if (best.empty() || v > bs) best = s, bs = v;
      }
      return best;
    };
    std::string p3 = pick(servers);
    ++count[p3];
    std::string p2 = pick({"s1", "s2"});  // s3 leaves
    if (p3 != "s3" && p2 != p3) ++moved;
  }
  for (const auto& s : servers) EXPECT_GT(count[s], 800) << s;
  EXPECT_EQ(moved, 0);  // only the keys of the server that left move
}

TEST(Routing, UploadKeyDependsOnContent) {
  WorkspaceUpload a;
  a.robot = "planar2";
  a.data = {1, 2, 3};
  WorkspaceUpload b = a;
  EXPECT_EQ(upload_key(a), upload_key(b));
  b.mpp = 0.01;
  EXPECT_NE(upload_key(a), upload_key(b));
  b = a;
  b.data[2] = 4;
  EXPECT_NE(upload_key(a), upload_key(b));
}

TEST(ServerConfig, FileThenDefaults) {
  std::string path = "/tmp/c2g-config-test-" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream f(path);
    f << "server:\n  id: alpha\n  workers: 3\n  cache_mb: 64\ndds:\n  domain: 17\n";
  }
  server::ServerConfig cfg;
  server::load_config_file(path, &cfg);
  EXPECT_EQ(cfg.id, "alpha");
  EXPECT_EQ(cfg.workers, 3);
  EXPECT_EQ(cfg.cache_bytes, 64u << 20);
  EXPECT_EQ(cfg.dds.domain, 17);
  EXPECT_EQ(cfg.load_workers, 1);
  {
    std::ofstream f(path);
    f << "server:\n  workers: many\n";
  }
  EXPECT_THROW(server::load_config_file(path, &cfg), std::runtime_error);
  std::remove(path.c_str());
}

// Per-server planner settings and the network keys: read, and a bad setting refused naming it.
TEST(ServerConfig, PlannerSettingsAndNetworkKeys) {
  const std::string path = "/tmp/c2g-config-settings-" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(path) << "server:\n  planner_settings: {astar: {max_lazy_rounds: 50}, rrt: {simplify: 0}}\n"
                         "dds:\n  listen: 198.18.0.1\n  peers: [198.18.0.2, 198.18.0.3]\n";
  server::ServerConfig cfg;
  server::load_config_file(path, &cfg);
  EXPECT_EQ(cfg.planner_settings.at("astar").at("max_lazy_rounds"), 50.0);
  EXPECT_EQ(cfg.planner_settings.at("rrt").at("simplify"), 0.0);
  EXPECT_EQ(cfg.dds.listen, "198.18.0.1");
  EXPECT_EQ(cfg.dds.peers, (std::vector<std::string>{"198.18.0.2", "198.18.0.3"}));
  for (const char* bad : {"{astar: {max_lazy_rounds: 0}}", "{astar: {stall_steps: 3}}", "{astarr: {}}"}) {
    std::ofstream(path) << "server:\n  planner_settings: " << bad << "\n";
    server::ServerConfig c;
    try {
      server::load_config_file(path, &c);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("planner_settings"), std::string::npos) << e.what();
    }
  }
  std::remove(path.c_str());
}

TEST(ServerConfig, FlagsOverrideFile) {
  std::string path = "/tmp/c2g-config-flags-" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream f(path);
    f << "server:\n  id: alpha\n  workers: 3\n";
  }
  CLI::App app;
  server::ServerFlags flags;
  flags.add_to(app);
  std::vector<std::string> args{"--workers", "5", "--config", path};
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  app.parse(args);
  auto cfg = flags.apply();
  EXPECT_EQ(cfg.id, "alpha");
  EXPECT_EQ(cfg.workers, 5);
  std::remove(path.c_str());
}

// A request's budgets must bound something: zero, negative, infinite or NaN seconds are refused, naming the key.
TEST(ServerConfig, TimeoutsArePositiveFiniteSeconds) {
  auto apply = [](std::vector<std::string> args) {
    CLI::App app;
    server::ServerFlags flags;
    flags.add_to(app);
    std::reverse(args.begin(), args.end());
    app.parse(args);
    return flags.apply();
  };
  const auto cfg = apply({"--max-timeout", "2.5", "--default-timeout", "0.5"});
  EXPECT_DOUBLE_EQ(cfg.max_timeout_s, 2.5);
  EXPECT_DOUBLE_EQ(cfg.default_timeout_s, 0.5);
  for (const char* bad : {"0", "-1", "inf", "nan"}) {
    try {
      apply({"--max-timeout", bad});
      ADD_FAILURE() << "max_timeout_s " << bad << " accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("max_timeout_s"), std::string::npos) << e.what();
    }
  }
  std::string path = "/tmp/c2g-config-timeout-" + std::to_string(::getpid()) + ".yaml";
  {
    std::ofstream f(path);
    f << "server:\n  default_timeout_s: 0\n";
  }
  server::ServerConfig file_cfg;
  EXPECT_THROW(server::load_config_file(path, &file_cfg), std::runtime_error);
  std::remove(path.c_str());
}

TEST(Domain, FlagThenEnvironment) {
  EXPECT_EQ(dds::resolve_domain(5), 5);
  ::setenv("C2G_DOMAIN_ID", "42", 1);
  EXPECT_EQ(dds::resolve_domain(-1), 42);
  ::setenv("C2G_DOMAIN_ID", "x", 1);
  EXPECT_THROW(dds::resolve_domain(-1), std::invalid_argument);
  ::unsetenv("C2G_DOMAIN_ID");
  EXPECT_EQ(dds::resolve_domain(-1), 0);
}

// Shared memory is off unless asked for (dds_options.hpp: why); C2G_DDS_SHM overrides the option both ways.
TEST(SharedMemory, OffByDefaultAndTheVariableWins) {
  const char* before = std::getenv("C2G_DDS_SHM");
  const std::string saved = before ? before : "";
  ::unsetenv("C2G_DDS_SHM");
  dds::ParticipantOptions o;
  EXPECT_FALSE(dds::uses_shared_memory(o));
  o.shared_memory = true;
  EXPECT_TRUE(dds::uses_shared_memory(o));
  ::setenv("C2G_DDS_SHM", "0", 1);
  EXPECT_FALSE(dds::uses_shared_memory(o));
  ::setenv("C2G_DDS_SHM", "1", 1);
  EXPECT_TRUE(dds::uses_shared_memory(dds::ParticipantOptions{}));
  ::setenv("C2G_DDS_SHM", "yes", 1);
  EXPECT_THROW(dds::uses_shared_memory(o), std::invalid_argument);
  if (saved.empty())
    ::unsetenv("C2G_DDS_SHM");
  else
    ::setenv("C2G_DDS_SHM", saved.c_str(), 1);
}

}  // namespace
}  // namespace c2g
