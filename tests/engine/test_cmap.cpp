// C-map builders against each other and against analytic capsule/box cases; the .npy export.
#include <gtest/gtest.h>

#include "c2g/cmap/cmap_builder.hpp"
#include "c2g/common/npy.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

TEST(CapsuleBox, AnalyticCases) {
  const Capsule c{{0, 0, 0}, {1, 0, 0}, 0.1};
  // A box 0.05 above the segment overlaps; 0.15 above does not; beyond the end cap the distance is radial.
  EXPECT_TRUE(capsule_overlaps_box(c, {0.4, 0.05, -0.1}, {0.6, 0.2, 0.1}));
  EXPECT_FALSE(capsule_overlaps_box(c, {0.4, 0.15, -0.1}, {0.6, 0.2, 0.1}));
  EXPECT_TRUE(capsule_overlaps_box(c, {1.05, -0.05, -0.05}, {1.2, 0.05, 0.05}));
  // Corner case: the box corner at (1.08, 0.08) is sqrt(2) * 0.08 = 0.113 from the end point: no overlap.
  EXPECT_FALSE(capsule_overlaps_box(c, {1.08, 0.08, -0.1}, {1.3, 0.3, 0.1}));
  EXPECT_TRUE(capsule_overlaps_box(c, {1.06, 0.06, -0.1}, {1.3, 0.3, 0.1}));  // 0.085 away
  // A diagonal segment passing near a box corner.
  const Capsule d{{0, 0, 0}, {1, 1, 0}, 0.05};
  EXPECT_TRUE(capsule_overlaps_box(d, {0.5, 0.4, -1}, {1, 0.45, 1}));   // corner (0.5, 0.45): 0.05/sqrt2 = 0.035
  EXPECT_FALSE(capsule_overlaps_box(d, {0.6, 0.4, -1}, {1, 0.45, 1}));  // corner (0.6, 0.45): 0.15/sqrt2 = 0.106
}

double agreement(const CMap& a, const CMap& b) {
  EXPECT_EQ(a.total(), b.total());
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.total(); ++i) same += a.cells[i] == b.cells[i];
  return static_cast<double>(same) / static_cast<double>(a.total());
}

TEST(CMapBuilders, FastAgreesWithReferenceOnRandomPlanarWorkspaces) {
  for (std::uint64_t seed : {11u, 12u, 13u, 14u}) {
    auto scene = test::random_scene("planar2", seed);
    const CMap ref = build_cmap_reference(scene->robot(), scene->checker());
    const CMap fast = build_cmap_fast(scene->robot(), scene->workspace());
    EXPECT_GE(agreement(ref, fast), 0.999) << "seed " << seed;
    EXPECT_GT(ref.free_fraction(), 0.0);
    EXPECT_LT(ref.free_fraction(), 1.0) << "the workspace should block something";
  }
}

TEST(CMapBuilders, FastAgreesWithReferenceOnRandomArm3Workspaces) {
  for (std::uint64_t seed : {21u, 22u}) {
    auto scene = test::random_scene("arm3", seed);
    const CMap ref = build_cmap_reference(scene->robot(), scene->checker());
    const CMap fast = build_cmap_fast(scene->robot(), scene->workspace());
    EXPECT_GE(agreement(ref, fast), 0.999) << "seed " << seed;
  }
}

// The tables object keys a table by the robot's whole definition (base included) and the grid geometry, keeps the
// most recent ones within its bounds and counts their bytes.
TEST(CMapTables, KeyedByRobotDefinitionAndGridWithinTheirBounds) {
  const auto robot = test::shipped_robot("planar2");
  const auto same = test::shipped_robot("planar2");
  const auto moved = robot->at_base(Eigen::Vector3d(0.55, 0.5, 0));
  EXPECT_EQ(robot->definition(), same->definition());
  EXPECT_NE(robot->definition(), moved->definition());
  EXPECT_NE(robot->definition(), test::shipped_robot("arm3")->definition());
  std::vector<uint8_t> gray(64 * 64, 255);
  for (int r = 10; r < 20; ++r)
    for (int c = 40; c < 50; ++c) gray[static_cast<std::size_t>(r) * 64 + c] = 0;
  SourceParams opt;
  opt.mpp = 1.0 / 64;
  const Workspace ws = workspace_from_gray(gray, 64, 64, *robot, opt);
  const Workspace wider = workspace_from_gray(std::vector<uint8_t>(64 * 80, 255), 64, 80, *robot, opt);

  CMapTables tables;
  const auto t = tables.table(*robot, ws);
  EXPECT_EQ(tables.table(*same, ws), t) << "the same definition and grid share one table";
  EXPECT_EQ(tables.memory_bytes(), t->memory_bytes());
  const auto t_moved = tables.table(*moved, ws);
  EXPECT_NE(t_moved, t) << "another base is another table";
  EXPECT_NE(tables.table(*robot, wider), t) << "another grid is another table";
  EXPECT_EQ(tables.size(), 3u);
  EXPECT_EQ(build_cmap_fast(*robot, ws, &tables).cells, build_cmap_fast(*robot, ws).cells);
  EXPECT_NE(build_cmap_fast(*moved, ws, &tables).cells, build_cmap_fast(*robot, ws, &tables).cells);

  CMapTables two(std::size_t(1) << 40, 2);
  two.table(*robot, ws);
  two.table(*moved, ws);
  two.table(*robot, wider);
  EXPECT_EQ(two.size(), 2u) << "at most max_tables, the least recent out";
  CMapTables none(t->memory_bytes() - 1);
  EXPECT_NE(none.table(*robot, ws), nullptr) << "a table above max_bytes is used";
  EXPECT_EQ(none.size(), 0u) << "and not kept";
  EXPECT_EQ(none.memory_bytes(), 0u);
}

TEST(CMapBuilders, EmptyWorkspaceIsFreeForThePlanarArm) {
  auto robot = test::shipped_robot("planar2");
  std::vector<uint8_t> white(64 * 64, 255);
  SourceParams opt;
  opt.mpp = 1.0 / 64;
  const Workspace ws = workspace_from_gray(white, 64, 64, *robot, opt);
  EXPECT_DOUBLE_EQ(build_cmap_fast(*robot, ws).free_fraction(), 1.0);
}

TEST(CMapBuilders, CellCentresFollowTheContract) {
  auto robot = test::shipped_robot("planar2");
  const CMap m = empty_cmap(*robot);
  // Cell i of joint j is centred at min + (i + 0.5) (max - min) / n; joint 0 varies slowest.
  const Config c = m.center(m.flat({3, 5}));
  EXPECT_NEAR(c[0], -3.14159265 + 3.5 * 2 * 3.14159265 / 64, 1e-9);
  EXPECT_NEAR(c[1], -3.14159265 + 5.5 * 2 * 3.14159265 / 64, 1e-9);
  EXPECT_EQ(m.flat({3, 5}), 3u * 64 + 5);
}

TEST(Npy, RoundTrip) {
  const std::string path = test::temp_dir() + "/m.npy";
  std::vector<uint8_t> data{0, 1, 1, 0, 1, 0};
  write_npy_u8(path, data, {2, 3});
  std::vector<int> shape;
  EXPECT_EQ(read_npy_u8(path, &shape), data);
  EXPECT_EQ(shape, (std::vector<int>{2, 3}));
}

}  // namespace
}  // namespace c2g
