#include "test_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/learning/dataset.hpp"

namespace c2g::test {

namespace {

// The fast C-map builder's disk cache of these tests goes to a folder under /tmp, not the user's ~/.cache/c2g
// (cmap_table_cache.hpp); a C2G_CACHE_DIR set by the caller wins. Set before main(), so tool runs inherit it.
const bool kCacheDirSet = [] {
  const std::string dir = (std::filesystem::temp_directory_path() / "c2g-test-table-cache").string();
  return ::setenv("C2G_CACHE_DIR", dir.c_str(), 0) == 0;
}();

}  // namespace

std::string source_path(const std::string& relative) { return std::string(C2G_TEST_SOURCE_DIR) + "/" + relative; }

std::shared_ptr<RobotModel> shipped_robot(const std::string& name) {
  return load_robot(source_path("models/robots/" + name + ".yaml"));
}

std::string temp_dir() {
  char tmpl[] = "/tmp/c2g-test-XXXXXX";
  const char* dir = mkdtemp(tmpl);
  if (!dir) throw std::runtime_error("mkdtemp failed");
  static std::vector<std::string> dirs;
  static bool registered = false;
  dirs.push_back(dir);
  if (!registered) {
    registered = true;
    std::atexit([] {
      for (const auto& d : dirs) std::filesystem::remove_all(d);
    });
  }
  return dir;
}

void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

std::shared_ptr<PlanningScene> random_scene(const std::string& robot, std::uint64_t seed) {
  auto r = shipped_robot(robot);
  std::mt19937_64 rng(seed);
  DatasetOptions opt;
  opt.image_side = 128;
  // The random scenes of one robot share one grid geometry: one C-map table for this test process.
  static const auto tables = std::make_shared<CMapTables>();
  return std::make_shared<PlanningScene>(r, random_workspace(*r, opt, rng), tables);
}

Config random_free_config(PlanningScene& scene, std::mt19937_64& rng, const Config& other) {
  long want = -1;
  if (other.size()) want = scene.components()[static_cast<std::size_t>(scene.snap_to_free_cell(other))];
  return c2g::random_free_config(scene, rng, want);
}

}  // namespace c2g::test
