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

TEST(CMapBuilders, EmptyWorkspaceIsFreeForThePlanarArm) {
  auto robot = test::shipped_robot("planar2");
  std::vector<uint8_t> white(64 * 64, 255);
  ImageOptions opt;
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
