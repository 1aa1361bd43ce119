// The `c2g` tool against a running server: `c2g load`, and `c2g plan` / `c2g cmap` without --local.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "service_test_util.hpp"

namespace c2g::test {
namespace {

// Runs a shell command; returns its exit status and stdout.
int run(const std::string& cmd, std::string* out) {
  std::string full = "C2G_DOMAIN_ID=" + std::to_string(test_domain()) + " " + cmd;
  FILE* p = ::popen(full.c_str(), "r");
  if (!p) return -1;
  std::array<char, 4096> buf;
  out->clear();
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out->append(buf.data(), n);
  int st = ::pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

class ServiceCli : public ::testing::Test {
 protected:
  void SetUp() override {
    server_.start();
    ASSERT_TRUE(server_.running());
    dir_ = "/tmp/c2g-cli-test-" + std::to_string(::getpid());
    std::system(("mkdir -p " + dir_).c_str());
    auto img = pgm_image(256, 11, 2, 12);
    std::ofstream(dir_ + "/ws.pgm", std::ios::binary).write(reinterpret_cast<const char*>(img.data()), img.size());
    base_ = std::string(C2G_BIN) + " ";
    scene_ = " --robot " C2G_SOURCE_DIR "/models/robots/planar2.yaml --workspace " + dir_ + "/ws.pgm";
  }
  void TearDown() override { std::system(("rm -rf " + dir_).c_str()); }
  ServerProcess server_{{"--id", "cli-server"}};
  std::string dir_, base_, scene_;
};

TEST_F(ServiceCli, LoadThenPlanAndCMapThroughTheServer) {
  std::string out;
  ASSERT_EQ(run(base_ + "load" + scene_ + " --json --connect-timeout 20", &out), 0) << out;
  auto load = nlohmann::json::parse(out);
  EXPECT_EQ(load["status"], "ok");
  EXPECT_EQ(load["server_id"], "cli-server");
  std::string id = load["workspace_id"];
  EXPECT_EQ(id.rfind("ws-", 0), 0u);

  // The same upload again: same id, a cache hit.
  ASSERT_EQ(run(base_ + "load" + scene_ + " --json --connect-timeout 20", &out), 0) << out;
  EXPECT_EQ(nlohmann::json::parse(out)["workspace_id"], id);
  EXPECT_TRUE(nlohmann::json::parse(out)["cache_hit"].get<bool>());

  ASSERT_EQ(run(base_ + "plan" + scene_ +
                    " --start 1.5,0.1 --goal 1.9,-0.2 --planner astar --json --remote --connect-timeout 20",
                &out),
            0)
      << out;
  auto plan = nlohmann::json::parse(out);
  EXPECT_EQ(plan["status"], "ok");
  EXPECT_EQ(plan["trajectory"].front(), (std::vector<double>{1.5, 0.1}));
  EXPECT_EQ(plan["trajectory"].back(), (std::vector<double>{1.9, -0.2}));
  EXPECT_TRUE(plan["time_ms"].contains("round_trip"));  // it went through the server

  ASSERT_EQ(run(base_ + "cmap" + scene_ + " --out " + dir_ + "/remote.npy --remote --connect-timeout 20", &out), 0);
  ASSERT_EQ(run(base_ + "cmap" + scene_ + " --out " + dir_ + "/local.npy --local", &out), 0);
  std::ifstream a(dir_ + "/remote.npy", std::ios::binary), b(dir_ + "/local.npy", std::ios::binary);
  std::string ra((std::istreambuf_iterator<char>(a)), {}), rb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_FALSE(ra.empty());
  EXPECT_EQ(ra, rb);  // the server's C-map is the in-process one
}

TEST_F(ServiceCli, PlanFailureStatusesComeBackFromTheServer) {
  std::string out;
  int rc = run(base_ + "plan" + scene_ + " --start 9,0 --goal 1,1 --planner astar --json --remote --connect-timeout 20",
               &out);
  EXPECT_NE(rc, 0);
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["status"], "out_of_limits");
  EXPECT_FALSE(j["message"].get<std::string>().empty());
}

}  // namespace
}  // namespace c2g::test
