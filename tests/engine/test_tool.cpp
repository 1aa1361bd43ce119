// The c2g command-line tool against the contract of docs/contract.md (JSON, exit codes, .npy export).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "c2g/common/npy.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

struct ToolRun {
  int status;
  std::string out;
};

ToolRun run(const std::string& args) {
  const std::string cmd = std::string(C2G_BIN) + " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  ToolRun r{-1, ""};
  std::array<char, 4096> buf;
  while (std::size_t n = fread(buf.data(), 1, buf.size(), p)) r.out.append(buf.data(), n);
  r.status = WEXITSTATUS(pclose(p));
  return r;
}

class Tool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::temp_dir();
    // 1 m x 1 m at 256 px: a block right of the base, the rest free.
    cv::Mat img(256, 256, CV_8UC1, cv::Scalar(255));
    img(cv::Rect(200, 100, 30, 40)).setTo(0);
    image_ = dir_ + "/ws.png";
    cv::imwrite(image_, img);
    robot_ = test::source_path("models/robots/planar2.yaml");
  }
  std::string dir_, image_, robot_;
};

TEST_F(Tool, PlanPrintsTheContractJson) {
  const ToolRun r = run("plan --local --robot " + robot_ + " --workspace " + image_ +
                        " --mpp 0.00390625 --start 0.5,0.3 --goal -2.0,1.0 --planner astar --json");
  ASSERT_EQ(r.status, 0) << r.out;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["planner"], "astar");
  EXPECT_TRUE(j["verified"].get<bool>());
  const auto traj = j["trajectory"].get<std::vector<std::vector<double>>>();
  ASSERT_GE(traj.size(), 2u);
  EXPECT_EQ(traj.front(), (std::vector<double>{0.5, 0.3}));
  EXPECT_EQ(traj.back(), (std::vector<double>{-2.0, 1.0}));
  double len = 0;
  for (std::size_t i = 1; i < traj.size(); ++i)
    len += std::hypot(traj[i][0] - traj[i - 1][0], traj[i][1] - traj[i - 1][1]);
  EXPECT_NEAR(j["length"].get<double>(), len, 1e-9);
  EXPECT_GT(j["time_ms"]["total"].get<double>(), 0.0);
}

TEST_F(Tool, BadInputGivesStatusMessageAndNonZeroExit) {
  const std::string base = "plan --local --robot " + robot_ + " --workspace " + image_ + " --json --planner astar ";
  const auto status_of = [&](const std::string& args) {
    const ToolRun r = run(base + args);
    EXPECT_NE(r.status, 0) << args;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["message"].get<std::string>().empty());
    return j["status"].get<std::string>();
  };
  EXPECT_EQ(status_of("--start 0,0,0 --goal 1,1"), "bad_request");
  EXPECT_EQ(status_of("--start nan,0 --goal 1,1"), "bad_request");
  EXPECT_EQ(status_of("--start 0,0 --goal 9,1"), "out_of_limits");
  EXPECT_EQ(status_of("--start abc,0 --goal 1,1"), "bad_request");
  // Link 1 pointing into the block at x = 0.78..0.9 m, y = 0.45..0.61 m: start in collision.
  EXPECT_EQ(status_of("--start 0.0,0.0 --goal 1,1"), "start_in_collision");
  const ToolRun missing =
      run("plan --local --robot " + robot_ + " --workspace /nonexistent.png --start 0,0 --goal 1,1 --json");
  EXPECT_NE(missing.status, 0);
  EXPECT_EQ(nlohmann::json::parse(missing.out)["status"], "bad_request");
}

TEST_F(Tool, CmapWritesTheNpyContract) {
  const std::string out = dir_ + "/c.npy", png = dir_ + "/c.png";
  const ToolRun r =
      run("cmap --local --robot " + robot_ + " --workspace " + image_ + " --out " + out + " --png " + png);
  ASSERT_EQ(r.status, 0);
  std::vector<int> shape;
  const auto cells = read_npy_u8(out, &shape);
  EXPECT_EQ(shape, (std::vector<int>{64, 64}));
  // q = (0, 0) points the arm along +x through the block: cells around joint 0 = 0 are blocked.
  EXPECT_EQ(cells[32 * 64 + 32], 1);
  // q0 = pi/2 points up, away from the block.
  EXPECT_EQ(cells[48 * 64 + 32], 0);
  EXPECT_FALSE(cv::imread(png).empty());
}

TEST_F(Tool, HelpListsTheSubcommands) {
  const ToolRun r = run("--help");
  for (const char* sub : {"cmap", "plan", "render", "train", "dataset"}) EXPECT_NE(r.out.find(sub), std::string::npos);
}

}  // namespace
}  // namespace c2g

namespace c2g {
namespace {

TEST(ToolBench, QuickModeWritesTheCsvContractAndEveryOkRowIsVerified) {
  const std::string dir = test::temp_dir() + "/bench";
  const std::string cmd = std::string(C2G_BIN) + " bench --quick --robot " +
                          test::source_path("models/robots/planar2.yaml") +
                          " --planners astar,astar-lazy,rrtconnect --out " + dir + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream csv(dir + "/results.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("workspace,query,planner,regime,status,time_ms,length,verified", 0), 0u) << line;
  int rows = 0, ok = 0, cold = 0;
  while (std::getline(csv, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    ASSERT_GE(f.size(), 8u) << line;
    ++rows;
    cold += f[3] == "cold";
    if (f[4] == "ok") {
      ++ok;
      EXPECT_EQ(f[7], "true") << line;
      EXPECT_GT(std::stod(f[6]), 0.0);
    }
  }
  EXPECT_EQ(rows, 3 * 5 * 3);  // --quick: 3 workspaces x 5 queries, three planners
  EXPECT_EQ(cold, 3 * 3);
  EXPECT_GE(ok, rows - 2);
  for (const char* png : {"times_histogram.png", "time_mean_sd.png", "length_mean_sd.png"})
    EXPECT_FALSE(cv::imread(dir + "/" + png).empty()) << png;
  std::ifstream md(dir + "/summary.md");
  const std::string summary((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(summary.find("| astar |"), std::string::npos);
  EXPECT_NE(summary.find("machine:"), std::string::npos);
}

}  // namespace
}  // namespace c2g
