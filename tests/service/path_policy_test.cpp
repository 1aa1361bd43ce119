// The server's path policy (allow_paths): one test per refusal, on real files, folders and symlinks.
#include "c2g/server/path_policy.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "c2g/common/status.hpp"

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

}  // namespace
}  // namespace c2g::server
