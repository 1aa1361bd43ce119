// The service's cache bound covers everything a workspace costs: the scene (grid, C-map, components, checker with
// its distance fields, the depth field of a proof included), the learned context (encoding, goal functions) and the
// C-map tables shared by the workspaces of one grid geometry. Loads past the bound keep the accounted bytes within
// it and the process's resident memory within the bound plus a stated margin. In this process, no DDS.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

#include "c2g/server/planning_service.hpp"
#include "service_test_util.hpp"

namespace c2g::test {
namespace {

using server::GoalsQuery;
using server::PlanningService;
using server::ServiceOptions;

constexpr std::size_t kMiB = 1u << 20;

// AddressSanitizer keeps freed memory in quarantine (256 MB by default) and maps shadow memory: resident memory then
// says nothing about the bound, so only the accounting is checked there.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kResidentMeaningful = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kResidentMeaningful = false;
#else
constexpr bool kResidentMeaningful = true;
#endif
#else
constexpr bool kResidentMeaningful = true;
#endif

ServiceOptions options(std::size_t bound) {
  ServiceOptions o;
  o.robots_dir = C2G_SOURCE_DIR "/models/robots";
  o.models_dir = C2G_SOURCE_DIR "/models";  // planar2's shipped model: encodings and goal functions
  o.cache_bytes = bound;
  return o;
}

// A `side` px picture (1/256 m per px, planar2's base at (0.5 m, 0.5 m)) with random boxes and, when `ring`, a ring
// 0.30-0.40 m around the base: link 2 crosses it whenever the elbow is straight, so the configurations bent one way
// (q1 > 0) and the other (q1 < 0) are separate components, proven so (a proof builds the depth field).
WorkspaceUpload upload(int side, int seed, bool ring) {
  WorkspaceUpload up;
  up.robot = "planar2";
  up.kind = "image";
  up.name = "bound-" + std::to_string(side) + "-" + std::to_string(seed) + ".pgm";
  up.data = pgm_image(side, seed, 6, 14);
  if (ring) {
    const std::size_t header = up.data.size() - static_cast<std::size_t>(side) * side;
    for (int r = 0; r < side; ++r) {
      for (int c = 0; c < side; ++c) {
        const double x = (c + 0.5) / 256 - 0.5, y = (side - r - 0.5) / 256 - 0.5, d = std::hypot(x, y);
        if (d >= 0.30 && d <= 0.40) up.data[header + static_cast<std::size_t>(r) * side + c] = 0;
      }
    }
  }
  return up;
}

GoalsQuery query(const std::string& id, Config start, std::vector<Config> goals, double timeout_s = 1.0) {
  GoalsQuery q;
  q.workspace_id = id;
  q.start = std::move(start);
  q.goals = std::move(goals);
  q.planner = "c2g";
  q.timeout_s = timeout_s;
  return q;
}

Config q2(double a, double b) { return (Config(2) << a, b).finished(); }

std::size_t entry_bytes(const PlanningService& svc, const std::string& id) {
  for (const auto& e : svc.cache_stats().entries)
    if (e.id == id) return e.bytes;
  return 0;
}

// Resident set size of this process (bytes), from /proc/self/statm.
std::size_t resident_bytes() {
  std::ifstream f("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  f >> pages >> resident;
  return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

// Every part reports its bytes: the proof's depth field, the encoding and goal functions grow the entry, and the C-map
// table is counted once for all workspaces of its geometry.
TEST(CacheBound, EachPartOfAWorkspaceIsCounted) {
  PlanningService svc(options(512 * kMiB), "bound");
  const auto a = svc.load(upload(256, 1, true));
  ASSERT_EQ(a.status, Status::kOk) << a.message;
  const auto loaded = svc.cache_stats();
  // The table of a 256 px planar2 grid: per link-2 cell the voxels its capsule covers, about 7 MB.
  EXPECT_GT(loaded.shared_bytes, 1 * kMiB);
  const std::size_t scene_bytes = entry_bytes(svc, a.workspace_id);
  // Occupancy (twice: the scene's grid and the distance field's) and the outside field of 256^2 voxels.
  EXPECT_GE(scene_bytes, 256u * 256u * (2 + sizeof(float)));

  // Different components: the proof runs and builds the depth field (one float per voxel).
  const auto unreachable = svc.plan(query(a.workspace_id, q2(0.0, 2.5), {q2(0.0, -2.5)}));
  ASSERT_EQ(unreachable.status, Status::kUnreachable) << unreachable.message;
  const std::size_t with_proof = entry_bytes(svc, a.workspace_id);
  EXPECT_GE(with_proof, scene_bytes + 256u * 256u * sizeof(float));

  // A learned plan of ten goals: the encoding and ten goal functions.
  std::vector<Config> goals;
  for (int k = 0; k < 10; ++k) goals.push_back(q2(-3.0 + 0.6 * k, 2.2));
  const auto learned = svc.plan(query(a.workspace_id, q2(0.3, 2.4), goals));
  ASSERT_EQ(learned.results.size(), goals.size());
  const std::size_t with_model = entry_bytes(svc, a.workspace_id);
  EXPECT_GT(with_model, with_proof + 10 * 1000) << "encoding and goal functions not counted";

  // A second workspace of the same geometry shares the table: the shared bytes do not grow.
  const auto b = svc.load(upload(256, 2, false));
  ASSERT_EQ(b.status, Status::kOk) << b.message;
  const auto both = svc.cache_stats();
  EXPECT_EQ(both.shared_bytes, loaded.shared_bytes);
  EXPECT_EQ(both.bytes, both.shared_bytes + with_model + entry_bytes(svc, b.workspace_id));
  // Another geometry adds its own table.
  ASSERT_EQ(svc.load(upload(320, 3, false)).status, Status::kOk);
  EXPECT_GT(svc.cache_stats().shared_bytes, loaded.shared_bytes);
}

// Many distinct workspaces, three times the bound in all, each planned (a proof on half of them, learned plans on all):
// the accounted bytes never pass the bound, and resident memory after the warm-up grows by no more than the bound
// plus a margin.
//
// The margin, 32 MiB (half the bound), covers what the accounting does not see: the allocator keeps freed chunks of
// evicted workspaces for reuse and returns heap memory only from its top, so resident memory lags frees; FCL's bytes
// per box are an estimate (CollisionChecker::memory_bytes); one load's transient buffers (the decoded image, the
// distance transform's scratch, the table sweep's per-body flags) live only during that load.
TEST(CacheBound, ResidentMemoryStaysWithinTheBoundPlusAMargin) {
  constexpr std::size_t kBound = 64 * kMiB, kMargin = 32 * kMiB;
  PlanningService svc(options(kBound), "bound");
  std::vector<Config> goals;
  for (int k = 0; k < 10; ++k) goals.push_back(q2(-3.0 + 0.6 * k, 2.2));
  std::size_t loads = 0, loaded_bytes = 0, peak_accounted = 0;
  auto load_and_plan = [&](int seed) {
    // Two grid geometries (two tables), rings on every other workspace.
    const int side = seed % 3 == 0 ? 320 : 256;
    const auto ws = svc.load(upload(side, seed, seed % 2 == 0));
    ASSERT_EQ(ws.status, Status::kOk) << ws.message;
    ASSERT_FALSE(ws.cache_hit);
    svc.plan(query(ws.workspace_id, q2(0.0, 2.5), {q2(0.0, -2.5)}, 0.2));  // a proof where there is a ring
    const auto r = svc.plan(query(ws.workspace_id, q2(0.3, 2.4), goals, 0.5));
    ASSERT_EQ(r.results.size(), goals.size());
    const auto st = svc.cache_stats();
    loaded_bytes += entry_bytes(svc, ws.workspace_id);
    peak_accounted = std::max(peak_accounted, st.bytes);
    ASSERT_LE(st.bytes, st.capacity) << "after workspace " << seed << " of " << st.entries.size() << " cached";
    ++loads;
  };
  // Warm-up: the model, LibTorch, both tables and the allocator's arenas, then the baseline.
  for (int seed = 1000; seed < 1006; ++seed) load_and_plan(seed);
  const std::size_t baseline = resident_bytes();
  std::size_t peak = baseline;
  for (int seed = 0; seed < 400 && loaded_bytes < 3 * kBound; ++seed) {
    load_and_plan(seed);
    if (HasFatalFailure()) return;
    peak = std::max(peak, resident_bytes());
  }
  const auto st = svc.cache_stats();
  std::printf(
      "%zu loads, %.1f MiB accounted in all, %zu cached (%.1f MiB, %.1f MiB tables), %llu evictions; resident "
      "%.1f MiB after warm-up, peak %.1f MiB (+%.1f MiB; bound %zu MiB, margin %zu MiB)\n",
      loads, loaded_bytes / double(kMiB), st.entries.size(), st.bytes / double(kMiB), st.shared_bytes / double(kMiB),
      static_cast<unsigned long long>(st.evictions), baseline / double(kMiB), peak / double(kMiB),
      (peak - baseline) / double(kMiB), kBound / kMiB, kMargin / kMiB);
  EXPECT_GE(loaded_bytes, 3 * kBound) << "the loads should pass the bound several times over";
  EXPECT_GT(st.evictions, 0u);
  EXPECT_GT(st.shared_bytes, 0u);
  EXPECT_LE(peak_accounted, kBound);
  if (!kResidentMeaningful) GTEST_SKIP() << "resident memory under AddressSanitizer: not checked";
  EXPECT_LE(peak - baseline, kBound + kMargin);
}

}  // namespace
}  // namespace c2g::test
