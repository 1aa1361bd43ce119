// Workspace sources: image frame and threshold, OctoMap .bt/.ot, depth images, and refusal of bad input.
#include <gtest/gtest.h>
#include <octomap/octomap.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "c2g/common/status.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "test_support.hpp"

namespace c2g {
namespace {

std::vector<uint8_t> png_of(const cv::Mat& img) {
  std::vector<uint8_t> bytes;
  cv::imencode(".png", img, bytes);
  return bytes;
}

TEST(ImageSource, PixelFrameAndThreshold) {
  auto robot = test::shipped_robot("planar2");
  cv::Mat img(4, 8, CV_8UC1, cv::Scalar(255));
  img.at<uint8_t>(0, 7) = 0;    // top-right pixel: dark
  img.at<uint8_t>(3, 0) = 127;  // bottom-left: just below the threshold
  img.at<uint8_t>(2, 2) = 128;  // exactly the threshold: free
  ImageOptions opt;
  opt.mpp = 0.1;
  Workspace ws = workspace_from_image(png_of(img), *robot, opt);
  EXPECT_EQ(ws.size, Eigen::Vector3i(8, 4, 1));
  EXPECT_EQ(ws.occupied_count(), 2u);
  // Row 0 is the top: pixel (0, 7) is centred at x = 7.5 * 0.1, y = (4 - 0 - 0.5) * 0.1.
  Eigen::Vector3d lo, hi;
  ws.box(7, 3, 0, &lo, &hi);
  EXPECT_TRUE(ws.occ(7, 3, 0));
  EXPECT_NEAR((lo.head<2>() + hi.head<2>()).x() / 2, 0.75, 1e-12);
  EXPECT_NEAR((lo.head<2>() + hi.head<2>()).y() / 2, 0.35, 1e-12);
  EXPECT_TRUE(ws.occ(0, 0, 0));
  EXPECT_FALSE(ws.occ(2, 1, 0));
  EXPECT_LT(lo.z(), 0.0);  // the planar arm's plane z = 0 passes through the obstacle slabs
  EXPECT_GT(hi.z(), 0.0);
}

TEST(ImageSource, Arm3NeedsExtrusionAndUsesTheTable) {
  auto robot = test::shipped_robot("arm3");
  cv::Mat img(4, 4, CV_8UC1, cv::Scalar(0));
  ImageOptions opt;
  opt.mpp = 0.1;
  EXPECT_THROW(workspace_from_image(png_of(img), *robot, opt), InputError);
  opt.extrude = 0.2;
  Workspace ws = workspace_from_image(png_of(img), *robot, opt);
  Eigen::Vector3d lo, hi;
  ws.box(0, 0, 0, &lo, &hi);
  EXPECT_DOUBLE_EQ(lo.z(), 0.0);
  EXPECT_DOUBLE_EQ(hi.z(), 0.2);
}

TEST(ImageSource, RefusesCorruptEmptyAndHugeImages) {
  auto robot = test::shipped_robot("planar2");
  ImageOptions opt;
  EXPECT_THROW(workspace_from_image({}, *robot, opt), InputError);
  std::vector<uint8_t> junk(1000, 0x42);
  EXPECT_THROW(workspace_from_image(junk, *robot, opt), InputError);
  auto png = png_of(cv::Mat(16, 16, CV_8UC1, cv::Scalar(255)));
  png.resize(png.size() / 2);  // truncated
  EXPECT_THROW(workspace_from_image(png, *robot, opt), InputError);
  const auto huge = png_of(cv::Mat(2, kMaxImageSide + 1, CV_8UC1, cv::Scalar(255)));
  try {
    workspace_from_image(huge, *robot, opt);
    FAIL() << "huge image accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("limit"), std::string::npos) << e.what();
  }
  opt.mpp = -1;
  EXPECT_THROW(workspace_from_image(png_of(cv::Mat(4, 4, CV_8UC1, cv::Scalar(255))), *robot, opt), InputError);
}

std::vector<uint8_t> octree_bytes(const octomap::OcTree& tree, bool binary) {
  std::ostringstream out;
  if (binary)
    tree.writeBinaryConst(out);
  else
    tree.write(out);
  const std::string s = out.str();
  return {s.begin(), s.end()};
}

TEST(OctomapSource, BinaryAndFullFilesGiveTheSameVoxels) {
  auto robot = test::shipped_robot("arm3");
  octomap::OcTree tree(0.05);
  tree.updateNode(octomap::point3d(0.725f, 0.525f, 0.125f), true);  // one voxel near the arm
  tree.updateNode(octomap::point3d(5.0f, 5.0f, 0.1f), true);        // far outside the reach: cropped away
  for (bool binary : {true, false}) {
    Workspace ws = workspace_from_octomap(octree_bytes(tree, binary), *robot);
    EXPECT_EQ(ws.occupied_count(), 1u) << (binary ? ".bt" : ".ot");
    EXPECT_NEAR(ws.voxel.x(), 0.05, 1e-9);
    ws.for_each_occupied([&](int x, int y, int z) {
      Eigen::Vector3d lo, hi;
      ws.box(x, y, z, &lo, &hi);
      EXPECT_NEAR(((lo + hi) / 2 - Eigen::Vector3d(0.725, 0.525, 0.125)).norm(), 0.0, 1e-6);
    });
  }
}

TEST(OctomapSource, RefusesCorruptAndTruncatedFiles) {
  auto robot = test::shipped_robot("arm3");
  EXPECT_THROW(workspace_from_octomap({}, *robot), InputError);
  const std::string junk = "# Octomap OcTree binary file\nid OcTree\nsize 9999\nres 0.1\ndata\n\x01\x02";
  EXPECT_THROW(workspace_from_octomap({junk.begin(), junk.end()}, *robot), InputError);
  const std::string text = "hello";
  EXPECT_THROW(workspace_from_octomap({text.begin(), text.end()}, *robot), InputError);
}

TEST(OctomapSource, RealScanGeb079) {
  const std::string path = test::source_path("../shared/data/geb079.bt");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "../shared/data/geb079.bt not present";
  auto robot = test::shipped_robot("arm3");
  // Stand the arm in the corridor, on the floor of the scan.
  robot->set_base(Eigen::Vector3d(0.0, 0.0, -1.0));
  Workspace ws = workspace_from_octomap(read_file_bytes(path), *robot, "geb079");
  EXPECT_NEAR(ws.voxel.x(), 0.08, 1e-6);
  EXPECT_GT(ws.size.x(), 5);
  EXPECT_LE(ws.occupied.size(), kMaxWorkspaceVoxels);
}

TEST(DepthSource, FlatFloorWithABoxBecomesOccupiedVoxels) {
  auto robot = test::shipped_robot("arm3");
  // Camera 1 m above the table looking straight down; the floor is 1000 mm away, a box top at 800 mm.
  cv::Mat depth(60, 80, CV_16UC1, cv::Scalar(1000));
  depth(cv::Rect(50, 20, 10, 10)).setTo(800);
  depth.at<uint16_t>(0, 0) = 0;  // a missing reading is skipped
  std::vector<uint8_t> png;
  cv::imencode(".png", depth, png);
  DepthOptions opt;
  opt.fx = opt.fy = 80;
  opt.cx = 40;
  opt.cy = 30;
  opt.cam_pos = Eigen::Vector3d(0.5, 0.5, 1.0);
  opt.resolution = 0.02;
  Workspace ws = workspace_from_depth(png, *robot, opt);
  // Top of the box: z = 0.2 m. Image column u maps to x = 0.5 + (u + 0.5 - 40) * z / 80, rows to -y (camera down).
  int high = 0;
  ws.for_each_occupied([&](int x, int y, int z) {
    Eigen::Vector3d lo, hi;
    ws.box(x, y, z, &lo, &hi);
    if (lo.z() > 0.1) {
      ++high;
      EXPECT_GT(lo.x(), 0.5);  // the box is right of the image centre
    }
  });
  EXPECT_GT(high, 0);
  cv::Mat eight(4, 4, CV_8UC1, cv::Scalar(10));
  std::vector<uint8_t> wrong;
  cv::imencode(".png", eight, wrong);
  EXPECT_THROW(workspace_from_depth(wrong, *robot, opt), InputError);  // not 16-bit
  DepthOptions no_intrinsics;
  EXPECT_THROW(workspace_from_depth(png, *robot, no_intrinsics), InputError);
}

}  // namespace
}  // namespace c2g
