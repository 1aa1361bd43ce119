#include "test_support.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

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

Config random_config(const RobotModel& robot, std::mt19937_64& rng) {
  Config q(robot.dof());
  for (int j = 0; j < q.size(); ++j) {
    const auto& l = robot.limits()[static_cast<std::size_t>(j)];
    q[j] = std::uniform_real_distribution<double>(l.min, l.max)(rng);
  }
  return q;
}

Config random_free_config(PlanningScene& scene, std::mt19937_64& rng, const Config& other) {
  long want = -1;
  if (other.size()) want = scene.components()[static_cast<std::size_t>(scene.snap_to_free_cell(other))];
  return c2g::random_free_config(scene, rng, want);
}

std::string random_chain_robot(std::mt19937_64& rng, const std::string& dir, int planned, int fixed_after, int layout,
                               bool table, double radius_scale) {
  std::uniform_real_distribution<double> uni(0, 1);
  const int n = planned + fixed_after;
  std::ostringstream urdf, yaml;
  urdf.precision(17);
  yaml.precision(17);
  urdf << "<?xml version=\"1.0\"?>\n<robot name=\"random\">\n  <link name=\"l0\"/>\n";
  double previous = 0;  // length of the parent link: each joint sits at its far end
  for (int k = 0; k < n; ++k) {
    Eigen::Vector3d axis(0, 0, 1), origin(previous, 0, k == 0 && table ? 0.1 : 0.0);
    double roll = 0;
    if (layout == 1 && k > 0) axis = Eigen::Vector3d(0, -1, 0);
    if (layout == 2) {
      axis = Eigen::Vector3d(uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5).normalized();
      if (k > 0) origin += 0.03 * Eigen::Vector3d(uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5);
      roll = uni(rng);
    }
    const double len = 0.08 + 0.25 * uni(rng), r = radius_scale * (0.005 + 0.02 * uni(rng));
    urdf << "  <joint name=\"j" << k + 1 << "\" type=\"revolute\">\n    <parent link=\"l" << k
         << "\"/>\n    <child link=\"l" << k + 1 << "\"/>\n    <origin xyz=\"" << origin.x() << ' ' << origin.y() << ' '
         << origin.z() << "\" rpy=\"" << roll << " 0 0\"/>\n    <axis xyz=\"" << axis.x() << ' ' << axis.y() << ' '
         << axis.z() << "\"/>\n    <limit lower=\"-3.0\" upper=\"3.0\" effort=\"1\" velocity=\"1\"/>\n  </joint>\n"
         << "  <link name=\"l" << k + 1 << "\">\n    <collision>\n      <origin xyz=\"" << len / 2
         << " 0 0\" rpy=\"0 1.5707963267948966 0\"/>\n      <geometry><cylinder radius=\"" << r << "\" length=\"" << len
         << "\"/></geometry>\n    </collision>\n  </link>\n";
    previous = len;
  }
  urdf << "</robot>\n";
  static int counter = 0;
  const std::string stem = dir + "/chain" + std::to_string(counter++);
  write_file(stem + ".urdf", urdf.str());
  yaml << "urdf: " << stem << ".urdf\njoints: [";
  for (int k = 0; k < planned; ++k) yaml << (k ? ", " : "") << "j" << k + 1;
  yaml << "]\nfixed: {";
  for (int k = planned; k < n; ++k) yaml << (k > planned ? ", " : "") << "j" << k + 1 << ": " << 2 * uni(rng) - 1;
  yaml << "}\ncmap: {cells: [" << (planned == 2 ? "48, 48" : "20, 20, 20") << "]}\nbase: [0.5, 0.5, 0.0]\n";
  if (table) yaml << "table: {z: 0.0}\n";
  write_file(stem + ".yaml", yaml.str());
  return stem + ".yaml";
}

}  // namespace c2g::test
