// The server's path policy (allow_paths): one test per refusal, on real files, folders and symlinks; then the
// same policy through the planning service and the server's configuration.
#include "c2g/server/path_policy.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "c2g/common/status.hpp"
#include "c2g/server/config.hpp"
#include "c2g/server/planning_service.hpp"

namespace c2g::server {
namespace {

namespace fs = std::filesystem;

// tmp/root/{map.pgm, sub/deep.pgm, empty.pgm}, tmp/outside/secret.txt, tmp/root-sibling/x.pgm.
class PathPolicy : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/c2g-path-policy-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    tmp_ = tmpl;
    root_ = tmp_ / "root";
    fs::create_directories(root_ / "sub");
    fs::create_directories(tmp_ / "outside");
    fs::create_directories(tmp_ / "root-sibling");
    write(root_ / "map.pgm", "inside");
    write(root_ / "sub" / "deep.pgm", "deep");
    write(root_ / "empty.pgm", "");
    write(tmp_ / "outside" / "secret.txt", "secret");
    write(tmp_ / "root-sibling" / "x.pgm", "sibling");
    roots_ = {root_.string()};
  }
  void TearDown() override { fs::remove_all(tmp_); }

  static void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
  std::string read(const fs::path& p) const {
    auto b = read_under_roots(p.string(), roots_);
    return std::string(b.begin(), b.end());
  }
  // The message of the refusal, or "" when the read was allowed.
  std::string refusal(const std::string& p, const std::vector<std::string>& roots) const {
    try {
      read_under_roots(p, roots);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  std::string refusal(const fs::path& p) const { return refusal(p.string(), roots_); }

  fs::path tmp_, root_;
  std::vector<std::string> roots_;
};

TEST_F(PathPolicy, ReadsFilesUnderARoot) {
  EXPECT_EQ(read(root_ / "map.pgm"), "inside");
  EXPECT_EQ(read(root_ / "sub" / "deep.pgm"), "deep");
  // A symlink that stays inside the roots is fine.
  fs::create_symlink(root_ / "sub" / "deep.pgm", root_ / "alias.pgm");
  EXPECT_EQ(read(root_ / "alias.pgm"), "deep");
}

TEST_F(PathPolicy, RefusesWithoutRoots) {
  EXPECT_NE(refusal((root_ / "map.pgm").string(), {}).find("no path roots"), std::string::npos);
}

TEST_F(PathPolicy, RefusesRelativePaths) {
  ASSERT_EQ(::chdir(root_.c_str()), 0);
  EXPECT_NE(refusal(fs::path("map.pgm")).find("not absolute"), std::string::npos);
  ASSERT_EQ(::chdir("/"), 0);
}

TEST_F(PathPolicy, RefusesDotDotEvenWhenItStaysInside) {
  EXPECT_NE(refusal(root_ / "sub" / ".." / "map.pgm").find("'..'"), std::string::npos);
  EXPECT_NE(refusal(root_ / ".." / "outside" / "secret.txt").find("'..'"), std::string::npos);
}

TEST_F(PathPolicy, RefusesFilesOutsideTheRoots) {
  EXPECT_NE(refusal(tmp_ / "outside" / "secret.txt").find("outside the folders"), std::string::npos);
  EXPECT_NE(refusal(fs::path("/etc/passwd")).find("outside the folders"), std::string::npos);
}

TEST_F(PathPolicy, RefusesASiblingFolderWithTheRootAsPrefix) {
  EXPECT_NE(refusal(tmp_ / "root-sibling" / "x.pgm").find("outside the folders"), std::string::npos);
}

TEST_F(PathPolicy, RefusesASymlinkToAFileOutside) {
  fs::create_symlink(tmp_ / "outside" / "secret.txt", root_ / "link.pgm");
  EXPECT_NE(refusal(root_ / "link.pgm").find("leads outside"), std::string::npos);
}

TEST_F(PathPolicy, RefusesAPathThroughASymlinkedFolderOutside) {
  fs::create_directory_symlink(tmp_ / "outside", root_ / "door");
  EXPECT_NE(refusal(root_ / "door" / "secret.txt").find("leads outside"), std::string::npos);
}

TEST_F(PathPolicy, RefusesWhatIsNotARegularNonEmptyFile) {
  EXPECT_NE(refusal(root_ / "sub").find("not a regular file"), std::string::npos);
  EXPECT_NE(refusal(root_ / "empty.pgm").find("is empty"), std::string::npos);
  EXPECT_NE(refusal(root_ / "missing.pgm").find("cannot open"), std::string::npos);
  ASSERT_EQ(::mkfifo((root_ / "fifo").c_str(), 0600), 0);
  EXPECT_NE(refusal(root_ / "fifo").find("not a regular file"), std::string::npos);  // and does not hang
}

TEST_F(PathPolicy, RootThatIsASymlinkWorksByEitherName) {
  fs::create_directory_symlink(root_, tmp_ / "root-link");
  std::vector<std::string> roots{(tmp_ / "root-link").string()};
  EXPECT_EQ(refusal((tmp_ / "root-link" / "map.pgm").string(), roots), "");
  EXPECT_EQ(refusal((root_ / "map.pgm").string(), roots), "");
}

TEST_F(PathPolicy, ConfiguredRootsMustExist) {
  EXPECT_THROW(canonical_roots({(tmp_ / "nope").string()}), std::runtime_error);
  EXPECT_THROW(canonical_roots({(root_ / "map.pgm").string()}), std::runtime_error);
  EXPECT_EQ(canonical_roots({(root_ / "sub" / "..").string()}), std::vector<std::string>{root_.string()});
}

// A 64 x 64 white PGM (free everywhere).
std::string white_pgm() { return "P5\n64 64\n255\n" + std::string(64 * 64, '\xff'); }

ServiceOptions service_options() {
  ServiceOptions o;
  o.robots_dir = C2G_SOURCE_DIR "/models/robots";
  o.models_dir = "/nonexistent";
  return o;
}

WorkspaceUpload path_upload(const fs::path& p) {
  WorkspaceUpload up;
  up.robot = "planar2";
  up.kind = "image";
  up.path = p.string();
  return up;
}

TEST_F(PathPolicy, ServiceRefusesPathsByDefault) {
  write(root_ / "free.pgm", white_pgm());
  ServiceOptions o = service_options();
  EXPECT_FALSE(o.allow_paths);
  PlanningService svc(o, "unit");
  auto r = svc.load(path_upload(root_ / "free.pgm"));
  EXPECT_EQ(r.status, Status::kBadRequest);
  EXPECT_NE(r.message.find("allow_paths: false"), std::string::npos) << r.message;
}

TEST_F(PathPolicy, ServiceReadsOnlyUnderItsRoots) {
  write(root_ / "free.pgm", white_pgm());
  write(tmp_ / "outside" / "free.pgm", white_pgm());
  fs::create_symlink(tmp_ / "outside" / "free.pgm", root_ / "escape.pgm");
  ServiceOptions o = service_options();
  o.allow_paths = true;
  o.path_roots = {root_.string()};
  PlanningService svc(o, "unit");
  auto ok = svc.load(path_upload(root_ / "free.pgm"));
  ASSERT_EQ(ok.status, Status::kOk) << ok.message;
  WorkspaceUpload bytes = path_upload("");
  bytes.path.clear();
  const std::string pgm = white_pgm();
  bytes.data.assign(pgm.begin(), pgm.end());
  bytes.name = "free.pgm";
  EXPECT_EQ(svc.load(bytes).workspace_id, ok.workspace_id);  // the same workspace, read from the path
  for (const fs::path& bad : {tmp_ / "outside" / "free.pgm", root_ / "escape.pgm", root_ / "sub" / ".." / "free.pgm"}) {
    auto r = svc.load(path_upload(bad));
    EXPECT_EQ(r.status, Status::kBadRequest) << bad;
    EXPECT_EQ(r.message.find(root_.string() + ","), std::string::npos) << "the refusal lists the roots: " << r.message;
  }
}

ServerConfig parse_flags(std::vector<std::string> args) {
  CLI::App app;
  ServerFlags flags;
  flags.add_to(app);
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  app.parse(args);
  return flags.apply();
}

TEST_F(PathPolicy, ServerConfigNeedsExistingRootsWhenPathsAreOn) {
  EXPECT_FALSE(parse_flags({}).allow_paths);
  EXPECT_THROW(parse_flags({"--allow-paths", "true"}), std::runtime_error);
  EXPECT_THROW(parse_flags({"--allow-paths", "true", "--path-root", (tmp_ / "nope").string()}), std::runtime_error);
  auto cfg = parse_flags({"--allow-paths", "true", "--path-root", root_.string(), "--path-root", tmp_.string()});
  EXPECT_TRUE(cfg.allow_paths);
  EXPECT_EQ(cfg.path_roots, (std::vector<std::string>{root_.string(), tmp_.string()}));

  fs::path yaml = tmp_ / "server.yaml";
  write(yaml, "server:\n  allow_paths: true\n  path_roots: [" + root_.string() + "]\n");
  cfg = parse_flags({"--config", yaml.string()});
  EXPECT_TRUE(cfg.allow_paths);
  EXPECT_EQ(cfg.path_roots, std::vector<std::string>{root_.string()});
}

}  // namespace
}  // namespace c2g::server
