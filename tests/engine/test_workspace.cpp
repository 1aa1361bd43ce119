// Workspace sources: image frame and threshold, OctoMap .bt/.ot, overhead depth images (table, frame, missing and
// far readings, C-map against the extruded image), and refusal of bad input.
#include <gtest/gtest.h>
#include <octomap/octomap.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <opencv2/imgcodecs.hpp>

#include "c2g/cmap/cmap_builder.hpp"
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
  SourceParams opt;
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
  SourceParams opt;
  opt.mpp = 0.1;
  try {
    workspace_from_image(png_of(img), *robot, opt);
    FAIL() << "no extrusion height accepted";
  } catch (const InputError& e) {
    // Field terms, not command-line flags: DDS clients receive this message too.
    EXPECT_NE(std::string(e.what()).find("extrusion height"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
  opt.extrude = 0.2;
  Workspace ws = workspace_from_image(png_of(img), *robot, opt);
  Eigen::Vector3d lo, hi;
  ws.box(0, 0, 0, &lo, &hi);
  EXPECT_DOUBLE_EQ(lo.z(), 0.0);
  EXPECT_DOUBLE_EQ(hi.z(), 0.2);
}

// A robot on a table that is not Arm3: the image source reads the table from the RobotModel interface.
class TableRobot : public RobotModel {
 public:
  TableRobot() {
    limits_ = {{-1, 1}};
    cells_ = {8};
  }
  std::string kind() const override { return "table-robot"; }
  std::vector<Capsule> bodies(const Config&) const override { return {}; }
  std::vector<int> body_joint_prefix() const override { return {}; }
  bool self_or_table_collision(const Config&) const override { return false; }
  std::vector<double> lever_arms() const override { return {0.0}; }
  void reach_box(Eigen::Vector3d* lo, Eigen::Vector3d* hi) const override {
    *lo = Eigen::Vector3d::Zero();
    *hi = Eigen::Vector3d::Ones();
  }
  Eigen::Vector3d base() const override { return Eigen::Vector3d::Zero(); }
  std::shared_ptr<const RobotModel> at_base(const Eigen::Vector3d&) const override {
    return std::make_shared<TableRobot>(*this);
  }
  std::string definition() const override { return kind(); }
  double table_z() const override { return 0.3; }
};

TEST(ImageSource, AnyRobotWithATablePutsTheBoxesOnIt) {
  const TableRobot robot;
  SourceParams opt;
  opt.mpp = 0.1;
  opt.extrude = 0.25;
  const Workspace ws = workspace_from_image(png_of(cv::Mat(2, 2, CV_8UC1, cv::Scalar(0))), robot, opt);
  Eigen::Vector3d lo, hi;
  ws.box(0, 0, 0, &lo, &hi);
  EXPECT_DOUBLE_EQ(lo.z(), 0.3);
  EXPECT_DOUBLE_EQ(hi.z(), 0.55);
  EXPECT_TRUE(std::isnan(test::shipped_robot("planar2")->table_z()));
  EXPECT_DOUBLE_EQ(test::shipped_robot("arm3")->table_z(), 0.0);
}

TEST(ImageSource, RefusesCorruptEmptyAndHugeImages) {
  auto robot = test::shipped_robot("planar2");
  SourceParams opt;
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
  // A valid file whose resolution is beyond kMaxCoordinate (fuzzing: 7.7e70 m overflowed OctoMap's float box).
  octomap::OcTree coarse(2 * kMaxCoordinate);
  coarse.updateNode(octomap::point3d(0.5f, 0.5f, 0.1f), true);
  try {
    workspace_from_octomap(octree_bytes(coarse, true), *robot, "coarse.bt");
    ADD_FAILURE() << "a 2e6 m resolution was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("coarse.bt: resolution 2000000.000000 m is above the limit"),
              std::string::npos)
        << e.what();
  }
}

// OctoMap's keys end 32768 voxels from 0 (3276.8 m at 0.1 m). A reach past them (fuzzing: OctoMap's box iterator
// then dereferenced a null tree) reads as unmapped, free space; the part within the keys keeps its voxels.
TEST(OctomapSource, AReachPastTheMapsKeysIsUnmappedSpace) {
  const std::shared_ptr<const RobotModel> robot = test::shipped_robot("arm3");
  octomap::OcTree tree(0.1);
  tree.updateNode(octomap::point3d(3276.45f, 0.55f, 0.15f), true);  // the last voxel column inside the keys
  const auto bytes = octree_bytes(tree, true);
  WorkspaceSpec spec;
  spec.kind = "octomap";
  spec.name = "edge.bt";
  spec.robot.base = Vec3{4000, 0.5, 0};  // the whole reach past the keys
  EXPECT_EQ(load_workspace(bytes, robot, spec).workspace.occupied_count(), 0u);
  spec.robot.base = Vec3{3276.5, 0.5, 0};  // the reach straddles the keys' end
  const Workspace ws = load_workspace(bytes, robot, spec).workspace;
  ASSERT_EQ(ws.occupied_count(), 1u);
  ws.for_each_occupied([&](int x, int y, int z) {
    Eigen::Vector3d lo, hi;
    ws.box(x, y, z, &lo, &hi);
    EXPECT_NEAR(((lo + hi) / 2 - Eigen::Vector3d(3276.45, 0.55, 0.15)).norm(), 0.0, 1e-3);
  });
}

// A base in the spec places a copy of the robot: the robot passed in (shared by other scenes) keeps its base.
TEST(LoadWorkspace, TheBaseTravelsWithTheWorkspace) {
  const std::shared_ptr<const RobotModel> robot = test::shipped_robot("planar2");
  const Eigen::Vector3d home = robot->base();
  WorkspaceSpec spec;
  spec.kind = "image";
  spec.name = "white.png";
  spec.robot.base = Vec3{0.3, 0.6, 0};
  const Eigen::Vector3d at(0.3, 0.6, 0);
  const auto bytes = png_of(cv::Mat(256, 256, CV_8UC1, cv::Scalar(255)));
  const PlacedWorkspace placed = load_workspace(bytes, robot, spec);
  EXPECT_EQ(robot->base(), home);
  EXPECT_EQ(placed.robot->base(), at);
  EXPECT_EQ(placed.robot->bodies(Config::Zero(2))[0].a, at);
  spec.robot.base.reset();
  EXPECT_EQ(load_workspace(bytes, robot, spec).robot, robot) << "no base: the robot itself";
  // A base from a request is checked as a robot file's is (fuzzing: a NaN base gave NaN capsules).
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), 2 * kMaxCoordinate}) {
    spec.robot.base = Vec3{0.3, bad, 0};
    try {
      load_workspace(bytes, robot, spec);
      ADD_FAILURE() << "accepted a base y of " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("the robot base's y ="), std::string::npos) << e.what();
    }
  }
}

// A finite but enormous scale (a fuzz finding: 1.4e308 m per pixel) made FCL's box tree of infinite boxes crash.
// Every source's grid must end within kMaxCoordinate; the error says where it reaches.
TEST(LoadWorkspace, RefusesAGridBeyondAThousandKilometres) {
  const std::shared_ptr<const RobotModel> robot = test::shipped_robot("planar2");
  WorkspaceSpec spec;
  spec.kind = "image";
  spec.name = "tiles.png";
  const auto bytes = png_of(cv::Mat(332, 2, CV_8UC1, cv::Scalar(0)));
  spec.params.mpp = kMaxCoordinate / 332 * 0.99;  // 332 rows end just inside
  EXPECT_NO_THROW(load_workspace(bytes, robot, spec));
  // Just past the limit along y (332 rows); at 1.4e308 the 2 columns overflow to inf along x first.
  for (auto [mpp, where] :
       {std::pair{kMaxCoordinate / 332 * 1.01, "m along y"}, {1.4187596333761833e308, "inf m along x"}}) {
    spec.params.mpp = mpp;
    try {
      load_workspace(bytes, robot, spec);
      ADD_FAILURE() << "accepted " << mpp << " m per pixel";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("tiles.png: the workspace reaches"), std::string::npos) << m;
      EXPECT_NE(m.find(where), std::string::npos) << m;
    }
  }
}

TEST(OctomapSource, RealScanGeb079) {
  const std::string path = test::source_path("../shared/data/geb079.bt");
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "../shared/data/geb079.bt not present";
  // Stand the arm in the corridor on the floor of the scan, whose top is z = 0 at the origin (the scan spans
  // z -0.32 .. 2.8 m; the floor voxels there are [-0.08, 0)).
  const auto robot = test::shipped_robot("arm3")->at_base(Eigen::Vector3d(0.0, 0.0, 0.0));
  Workspace ws = workspace_from_octomap(read_file_bytes(path), *robot, "geb079");
  EXPECT_NEAR(ws.voxel.x(), 0.08, 1e-6);
  // The crop is the reach box (base +- (0.45 m of links + 0.03 m radius); z from the base - 0.03 m to the shoulder
  // + 0.48 m) on multiples of 0.08 m: x, y in [-0.48, 0.48), z in [-0.08, 0.64).
  EXPECT_EQ(ws.size, Eigen::Vector3i(12, 12, 9));
  EXPECT_NEAR(ws.origin.x(), -0.48, 1e-9);
  EXPECT_NEAR(ws.origin.z(), -0.08, 1e-9);
  // Every voxel is what OctoMap itself says at its centre.
  octomap::OcTree tree(path);
  std::size_t mismatches = 0;
  for (int z = 0; z < ws.size.z(); ++z)
    for (int y = 0; y < ws.size.y(); ++y)
      for (int x = 0; x < ws.size.x(); ++x) {
        Eigen::Vector3d lo, hi;
        ws.box(x, y, z, &lo, &hi);
        const Eigen::Vector3d c = (lo + hi) / 2;
        const octomap::OcTreeNode* node = tree.search(c.x(), c.y(), c.z());
        if ((node != nullptr && tree.isNodeOccupied(node)) != ws.occ(x, y, z)) ++mismatches;
      }
  EXPECT_EQ(mismatches, 0u);
  // Here the scan holds the floor under the robot (the whole bottom layer) and nothing above it.
  EXPECT_EQ(ws.occupied_count(), 12u * 12u);
  for (int y = 0; y < ws.size.y(); ++y)
    for (int x = 0; x < ws.size.x(); ++x) EXPECT_TRUE(ws.occ(x, y, 0));
}

// A synthetic depth camera for the tests: ray-casts the table plane and axis-aligned boxes (workspace frame) with
// the pinhole model of SourceParams and writes millimetres along the optical axis.
struct Box {
  Eigen::Vector3d lo, hi;
};

cv::Mat render_depth(const SourceParams& cam, int rows, int cols, double table_z, const std::vector<Box>& boxes) {
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(cam.cam_rpy[2], Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(cam.cam_rpy[1], Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(cam.cam_rpy[0], Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  const Eigen::Vector3d o(cam.cam_pos[0], cam.cam_pos[1], cam.cam_pos[2]);
  cv::Mat depth(rows, cols, CV_16UC1, cv::Scalar(0));
  for (int v = 0; v < rows; ++v)
    for (int u = 0; u < cols; ++u) {
      // Ray parameter t = depth along the optical axis (the camera-frame direction has z = 1).
      const Eigen::Vector3d d = rot * Eigen::Vector3d((u + 0.5 - cam.cx) / cam.fx, (v + 0.5 - cam.cy) / cam.fy, 1);
      double best = d.z() < 0 ? (table_z - o.z()) / d.z() : std::numeric_limits<double>::infinity();
      for (const Box& b : boxes) {
        double t0 = 0, t1 = std::numeric_limits<double>::infinity();
        for (int a = 0; a < 3 && t0 <= t1; ++a) {
          if (std::abs(d[a]) < 1e-12) {
            if (o[a] < b.lo[a] || o[a] > b.hi[a]) t0 = t1 + 1;
            continue;
          }
          const double ta = (b.lo[a] - o[a]) / d[a], tb = (b.hi[a] - o[a]) / d[a];
          t0 = std::max(t0, std::min(ta, tb));
          t1 = std::min(t1, std::max(ta, tb));
        }
        if (t0 <= t1) best = std::min(best, t0);
      }
      if (std::isfinite(best)) depth.at<uint16_t>(v, u) = static_cast<uint16_t>(std::lround(best * 1000));
    }
  return depth;
}

// Camera 1 m above the table's centre looking straight down, 400 x 400 px, 2.5 mm per pixel at the table.
SourceParams overhead_camera() {
  SourceParams opt;
  opt.fx = opt.fy = 400;
  opt.cx = opt.cy = 200;
  opt.cam_pos = {0.5, 0.5, 1.0};
  opt.depth_resolution = 0.02;
  return opt;
}

double agreement(const CMap& a, const CMap& b) {
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.total(); ++i) same += a.cells[i] == b.cells[i];
  return static_cast<double>(same) / static_cast<double>(a.total());
}

TEST(DepthSource, TableWithTwoBoxesGivesTheCMapOfTheExtrudedImage) {
  auto robot = test::shipped_robot("arm3");
  // Two boxes 0.19 m tall on the 2 cm grid (inset by 2 mm, so that no reading lies on a voxel boundary):
  // A covers x [0.70, 0.80], y [0.30, 0.42]; B covers x [0.22, 0.32], y [0.60, 0.70]. Both top out in the voxel
  // layer [0.18, 0.20), so the depth map is the image's boxes extruded by 0.20 m.
  const double in = 0.002;
  const std::vector<std::array<int, 4>> cells = {{35, 40, 15, 21}, {11, 16, 30, 35}};  // x0, x1, y0, y1 (2 cm)
  std::vector<Box> boxes;
  cv::Mat overhead(50, 50, CV_8UC1, cv::Scalar(255));
  for (const auto& c : cells) {
    boxes.push_back({Eigen::Vector3d(c[0] * 0.02 + in, c[2] * 0.02 + in, 0.0),
                     Eigen::Vector3d(c[1] * 0.02 - in, c[3] * 0.02 - in, 0.19)});
    for (int y = c[2]; y < c[3]; ++y)
      for (int x = c[0]; x < c[1]; ++x) overhead.at<uint8_t>(49 - y, x) = 0;  // row 0 is the top (y = 1 m)
  }
  const SourceParams cam = overhead_camera();
  const Workspace from_depth = workspace_from_depth(png_of(render_depth(cam, 400, 400, 0.0, boxes)), *robot, cam);
  SourceParams image;
  image.mpp = 0.02;
  image.extrude = 0.20;
  const Workspace from_image = workspace_from_image(png_of(overhead), *robot, image);
  // Voxels: A is 5 x 6 columns, B 5 x 5, each 10 layers of 2 cm; the table adds none. Each is where the image's
  // box is: under a dark pixel, between the table and 0.20 m.
  EXPECT_EQ(from_depth.occupied_count(), (5u * 6u + 5u * 5u) * 10u);
  std::size_t misplaced = 0;
  from_depth.for_each_occupied([&](int x, int y, int z) {
    Eigen::Vector3d lo, hi;
    from_depth.box(x, y, z, &lo, &hi);
    const Eigen::Vector3d c = (lo + hi) / 2;
    misplaced += !(c.z() > 0 && c.z() < 0.2 &&
                   from_image.occ(static_cast<int>(c.x() / 0.02), static_cast<int>(c.y() / 0.02), 0));
  });
  EXPECT_EQ(misplaced, 0u);
  const CMap a = build_cmap_fast(*robot, from_depth), b = build_cmap_fast(*robot, from_image);
  EXPECT_GE(agreement(a, b), 0.999);
  // The boxes matter: the image's C-map is not the empty table's.
  Workspace empty = from_image;
  std::fill(empty.occupied.begin(), empty.occupied.end(), 0);
  EXPECT_LT(agreement(b, build_cmap_fast(*robot, empty)), 0.99);
  EXPECT_GT(a.free_fraction(), 0.3);
}

TEST(DepthSource, RowZeroIsTheTopOfThePicture) {
  auto robot = test::shipped_robot("arm3");
  // A 20 cm box (reading 800 mm) in the top-left of the picture: rows and columns [40, 80). With z = 0.8 m and
  // f = 400 px, pixel centres of columns go to x = 0.5 + (u - 199.5) 0.002 in [0.181, 0.259] and, row 0 being
  // the top (+y), rows to y = 0.5 - (v - 199.5) 0.002 in [0.741, 0.819]: the box stands at x < 0.5, y > 0.5, in
  // the voxel columns x [0.18, 0.26) x y [0.74, 0.82).
  cv::Mat depth(400, 400, CV_16UC1, cv::Scalar(1000));
  depth(cv::Rect(40, 40, 40, 40)).setTo(800);
  const SourceParams cam = overhead_camera();
  const Workspace ws = workspace_from_depth(png_of(depth), *robot, cam);
  int high = 0;
  ws.for_each_occupied([&](int x, int y, int z) {
    Eigen::Vector3d lo, hi;
    ws.box(x, y, z, &lo, &hi);
    if (lo.z() < 0.05) return;  // only the box reaches up here (the old code also put the table lower down)
    ++high;
    EXPECT_GE(lo.x(), 0.18 - 1e-9);
    EXPECT_LE(hi.x(), 0.26 + 1e-9);
    EXPECT_GE(lo.y(), 0.74 - 1e-9);
    EXPECT_LE(hi.y(), 0.82 + 1e-9);
  });
  EXPECT_GT(high, 0);
  // The overhead image of the same footprint (row 0 on top there too: rows 9..12 are y [0.74, 0.82)) has the same
  // occupied columns.
  cv::Mat overhead(50, 50, CV_8UC1, cv::Scalar(255));
  overhead(cv::Rect(9, 9, 4, 4)).setTo(0);
  SourceParams image;
  image.mpp = 0.02;
  image.extrude = 0.2;
  const Workspace flat = workspace_from_image(png_of(overhead), *robot, image);
  std::size_t columns = 0;
  for (int y = 0; y < ws.size.y(); ++y)
    for (int x = 0; x < ws.size.x(); ++x) {
      Eigen::Vector3d lo, hi;
      ws.box(x, y, 0, &lo, &hi);
      bool any = false;
      for (int z = 0; z < ws.size.z(); ++z) any = any || ws.occ(x, y, z);
      columns += any;
      const int ix = static_cast<int>(std::lround(lo.x() / 0.02)), iy = static_cast<int>(std::lround(lo.y() / 0.02));
      EXPECT_EQ(any, flat.occ(ix, iy, 0)) << "column at x " << lo.x() << ", y " << lo.y();
    }
  EXPECT_EQ(columns, 16u);
}

TEST(DepthSource, ZeroAndFarReadingsAddNoVoxel) {
  auto robot = test::shipped_robot("arm3");
  // The camera inside the robot's reach (0.5 m above the table), so that a zero reading taken as a point at the
  // camera would land in the grid.
  SourceParams cam = overhead_camera();
  cam.cam_pos = {0.5, 0.5, 0.5};
  cv::Mat depth(400, 400, CV_16UC1, cv::Scalar(0));
  EXPECT_THROW(workspace_from_depth(png_of(depth), *robot, cam), InputError);  // no reading at all
  // One box top (310 mm: z = 0.19 m) at the image centre, 20 x 20 px: pixel centres at x, y = 0.5 +- 0.0071 m,
  // columns [0.48, 0.50) and [0.50, 0.52) in x and y, 10 layers each (0 to 0.20 m). No other pixel has a reading.
  depth(cv::Rect(190, 190, 20, 20)).setTo(310);
  Workspace ws = workspace_from_depth(png_of(depth), *robot, cam);
  EXPECT_EQ(ws.occupied_count(), 2u * 2u * 10u);
  // A second box top at 450 mm (z = 0.05 m), beyond a max_range of 0.4 m: skipped.
  depth(cv::Rect(20, 20, 40, 40)).setTo(450);
  cam.max_range = 0.4;
  EXPECT_EQ(workspace_from_depth(png_of(depth), *robot, cam).occupied_count(), 2u * 2u * 10u);
  cam.max_range = 5.0;
  EXPECT_GT(workspace_from_depth(png_of(depth), *robot, cam).occupied_count(), 2u * 2u * 10u);
}

TEST(DepthSource, FlatTableWithOneBoxLeavesFreeSpace) {
  auto robot = test::shipped_robot("arm3");
  // The case: camera at (0.5, 0.5, 1.0), every pixel 1000 mm (the table), then one 20 cm box.
  SourceParams cam;
  cam.fx = cam.fy = 200;
  cam.cx = cam.cy = 100;
  cam.cam_pos = {0.5, 0.5, 1.0};
  cv::Mat depth(200, 200, CV_16UC1, cv::Scalar(1000));
  const Workspace table = workspace_from_depth(png_of(depth), *robot, cam);
  EXPECT_EQ(table.occupied_count(), 0u);
  const double empty_free = build_cmap_fast(*robot, table).free_fraction();
  EXPECT_GT(empty_free, 0.5);                   // the table and the column alone (self-collision) block under half
  depth(cv::Rect(130, 40, 30, 30)).setTo(800);  // pixel centres at x, y in [0.622, 0.738]
  const Workspace ws = workspace_from_depth(png_of(depth), *robot, cam);
  EXPECT_GT(ws.occupied_count(), 0u);
  const double free = build_cmap_fast(*robot, ws).free_fraction();
  EXPECT_LT(free, empty_free);
  EXPECT_GT(free, 0.8 * empty_free);
}

TEST(DepthSource, RefusesEightBitImagesAndMissingIntrinsics) {
  auto robot = test::shipped_robot("arm3");
  const SourceParams opt = overhead_camera();
  cv::Mat eight(4, 4, CV_8UC1, cv::Scalar(10));
  EXPECT_THROW(workspace_from_depth(png_of(eight), *robot, opt), InputError);  // not 16-bit
  const auto png = png_of(cv::Mat(4, 4, CV_16UC1, cv::Scalar(1000)));
  try {
    workspace_from_depth(png, *robot, SourceParams());
    FAIL() << "no intrinsics accepted";
  } catch (const InputError& e) {
    // Field terms, not command-line flags: DDS clients receive this message too.
    EXPECT_NE(std::string(e.what()).find("focal lengths"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find("--"), std::string::npos) << e.what();
  }
  SourceParams bad = opt;
  bad.max_range = 0;
  EXPECT_THROW(workspace_from_depth(png, *robot, bad), InputError);
}

}  // namespace
}  // namespace c2g
