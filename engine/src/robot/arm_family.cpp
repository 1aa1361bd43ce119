#include "c2g/robot/arm_family.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "c2g/common/status.hpp"

namespace c2g {

namespace fs = std::filesystem;

ArmFamily arm_family(int joints, bool held_out) {
  if (joints != 2 && joints != 3) throw InputError("arm family: joints must be 2 or 3, got " + std::to_string(joints));
  ArmFamily f;
  f.joints = joints;
  // Training ranges hold planar2 and arm3; the held-out ranges are wider in every parameter.
  f.length_lo = held_out ? 0.12 : 0.15;
  f.length_hi = held_out ? 0.34 : 0.30;
  f.length2_lo = held_out ? 0.08 : 0.10;
  f.length2_hi = held_out ? 0.28 : 0.25;
  f.reach_max = held_out ? 0.49 : 0.47;
  f.radius_lo = held_out ? 0.005 : 0.008;
  f.radius_hi = held_out ? 0.045 : 0.035;
  f.offset_max = held_out ? 0.035 : 0.02;
  f.tilt_share = joints == 3 ? 0.5 : 0;
  f.tilt_max = held_out ? 0.35 : 0.25;
  f.wrist_share = held_out ? 0.4 : 0.3;
  f.wrist_max = held_out ? 0.10 : 0.08;
  f.range_lo = held_out ? 2.2 : 2.6;
  f.column_lo = held_out ? 0.04 : 0.06;
  f.column_hi = held_out ? 0.20 : 0.16;
  f.column_radius_lo = held_out ? 0.015 : 0.02;
  f.column_radius_hi = held_out ? 0.05 : 0.04;
  f.shoulder_min_lo = held_out ? -0.6 : -0.5;
  f.shoulder_min_hi = held_out ? -0.1 : -0.2;
  f.shoulder_max_lo = held_out ? 1.2 : 1.3;
  f.shoulder_max_hi = held_out ? 1.6 : 1.5708;
  f.elbow_lo = held_out ? 1.9 : 2.2;
  f.elbow_hi = held_out ? 2.9 : 2.8;
  return f;
}

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

std::string vec3(double x, double y, double z) { return num(x) + " " + num(y) + " " + num(z); }

// A link whose collision shape is a cylinder from its frame's origin to `end` (x, y in the link's plane z = 0):
// its capsule (urdf_robot.cpp) is that segment with that radius.
std::string link_xml(const std::string& name, double ex, double ey, double radius) {
  const double len = std::hypot(ex, ey);
  if (len <= 0) return "  <link name=\"" + name + "\"/>\n";
  // rpy (0, pi/2, yaw): the cylinder's z axis turned onto x, then about z onto the segment.
  return "  <link name=\"" + name + "\">\n    <collision>\n      <origin xyz=\"" + vec3(ex / 2, ey / 2, 0) +
         "\" rpy=\"0 1.5707963267948966 " + num(std::atan2(ey, ex)) + "\"/>\n      <geometry><cylinder radius=\"" +
         num(radius) + "\" length=\"" + num(len) + "\"/></geometry>\n    </collision>\n  </link>\n";
}

std::string joint_xml(const std::string& name, const std::string& parent, const std::string& child,
                      const std::string& xyz, const std::string& axis, double lo, double hi) {
  return "  <joint name=\"" + name + "\" type=\"revolute\">\n    <parent link=\"" + parent +
         "\"/>\n    <child link=\"" + child + "\"/>\n    <origin xyz=\"" + xyz +
         "\" rpy=\"0 0 0\"/>\n    <axis xyz=\"" + axis + "\"/>\n    <limit lower=\"" + num(lo) + "\" upper=\"" +
         num(hi) + "\" effort=\"10\" velocity=\"2.0\"/>\n  </joint>\n";
}

}  // namespace

DrawnArm draw_arm(const ArmFamily& f, std::mt19937_64& rng, const std::string& name) {
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * uni(rng); };
  DrawnArm arm;
  arm.name = name;
  auto& p = arm.params;
  double l1 = in(f.length_lo, f.length_hi), l2 = in(f.length2_lo, f.length2_hi);
  const bool wrist = uni(rng) < f.wrist_share;
  double l3 = wrist ? in(0.03, f.wrist_max) : 0;
  const double scale = std::min(1.0, f.reach_max / (l1 + l2 + l3));  // stay inside the 1 m workspace
  l1 *= scale;
  l2 *= scale;
  l3 *= scale;
  const double r1 = in(f.radius_lo, f.radius_hi), r2 = in(f.radius_lo, f.radius_hi);
  const double r3 = std::min(r2, in(f.radius_lo, f.radius_hi));
  const double offset = in(-f.offset_max, f.offset_max);
  const double wrist_angle = in(-1.2, 1.2);
  auto range = [&] { return std::pair{-in(f.range_lo, M_PI), in(f.range_lo, M_PI)}; };
  p = {{"l1", l1}, {"l2", l2}, {"r1", r1}, {"r2", r2}, {"offset", offset}, {"wrist", l3}};
  std::string xml =
      "<?xml version=\"1.0\"?>\n<!-- Drawn by c2g's arm family (engine/src/robot/arm_family.cpp). -->\n"
      "<robot name=\"" +
      name + "\">\n";
  std::string planned, tip = "link2";
  const std::string axis_z = "0 0 1";
  std::string elbow_axis = axis_z, shoulder_axis = axis_z;
  std::pair<double, double> r_shoulder = range(), r_elbow = range(), r_yaw{0, 0};
  if (f.joints == 2) {
    xml += "  <link name=\"base_link\"/>\n";
    xml += joint_xml("shoulder", "base_link", "link1", "0 0 0", axis_z, r_shoulder.first, r_shoulder.second);
    planned = "[shoulder, elbow]";
  } else {
    const double column = in(f.column_lo, f.column_hi), column_r = in(f.column_radius_lo, f.column_radius_hi);
    const bool tilted = uni(rng) < f.tilt_share;
    const double t1 = tilted ? in(-f.tilt_max, f.tilt_max) : 0, t2 = tilted ? in(-f.tilt_max, f.tilt_max) : 0;
    r_yaw = range();
    r_shoulder = {in(f.shoulder_min_lo, f.shoulder_min_hi), in(f.shoulder_max_lo, f.shoulder_max_hi)};
    r_elbow = {-in(f.elbow_lo, f.elbow_hi), in(f.elbow_lo, f.elbow_hi)};
    // Pitch about -y lifts a link pointing along +x; a tilt turns the axis about the link (x).
    shoulder_axis = vec3(0, -std::cos(t1), std::sin(t1));
    elbow_axis = vec3(0, -std::cos(t2), std::sin(t2));
    p.insert({{"column", column}, {"column_r", column_r}, {"tilt1", t1}, {"tilt2", t2}});
    xml += "  <link name=\"base_link\">\n    <collision>\n      <origin xyz=\"" + vec3(0, 0, column / 2) +
           "\" rpy=\"0 0 0\"/>\n      <geometry><cylinder radius=\"" + num(column_r) + "\" length=\"" + num(column) +
           "\"/></geometry>\n    </collision>\n  </link>\n";
    xml += joint_xml("yaw", "base_link", "turret", vec3(0, 0, column), axis_z, r_yaw.first, r_yaw.second);
    xml += "  <link name=\"turret\"/>\n";
    xml += joint_xml("shoulder", "turret", "link1", "0 0 0", shoulder_axis, r_shoulder.first, r_shoulder.second);
    planned = "[yaw, shoulder, elbow]";
  }
  xml += link_xml("link1", l1, offset, r1);
  xml += joint_xml("elbow", "link1", "link2", vec3(l1, offset, 0), elbow_axis, r_elbow.first, r_elbow.second);
  xml += link_xml("link2", l2, 0, r2);
  if (wrist) {
    xml += joint_xml("wrist", "link2", "link3", vec3(l2, 0, 0), f.joints == 2 ? axis_z : "0 -1 0", -M_PI, M_PI);
    xml += link_xml("link3", l3, 0, r3);
    tip = "link3";
  }
  p["wrist_angle"] = wrist ? wrist_angle : 0;  // every arm of a family has the same parameter names
  xml += "</robot>\n";
  arm.urdf = xml;
  // Mean half-range of the planned joints: the unit of the learned cost-to-go (hof_spec.hpp).
  double span = (r_shoulder.second - r_shoulder.first + r_elbow.second - r_elbow.first) / 2;
  if (f.joints == 3) span += (r_yaw.second - r_yaw.first) / 2;
  p["half_range"] = span / f.joints;
  p["reach"] = std::hypot(l1, offset) + l2 + l3;

  std::ostringstream y;
  y << "# " << name << ": a " << f.joints << "-joint arm drawn by `c2g arms` (engine/src/robot/arm_family.cpp):";
  for (const auto& [k, v] : p) y << " " << k << "=" << num(v);
  y << "\nurdf: " << name << ".urdf\nbase_link: base_link\ntip_link: " << tip << "\njoints: " << planned << "\n";
  if (wrist) y << "fixed: {wrist: " << num(wrist_angle) << "}\n";
  y << "cmap: {cells: " << (f.joints == 2 ? "[64, 64]" : "[32, 32, 32]") << "}\n";
  y << "base: [0.5, 0.5, 0.0]\n";
  if (f.joints == 3) y << "table: {z: 0.0}\n";
  arm.robot_file = y.str();
  return arm;
}

std::vector<std::string> write_arms(const ArmFamily& family, std::uint64_t seed, int count, const std::string& dir,
                                    const std::string& prefix) {
  if (count < 1 || count > 100000) throw InputError("arms: count must be in [1, 100000]");
  fs::create_directories(dir);
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(family.joints)};
  std::mt19937_64 rng(seq);
  std::vector<std::string> files;
  std::ofstream csv(fs::path(dir) / "arms.csv");
  for (int i = 0; i < count; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "%s-%03d", prefix.c_str(), i);
    const DrawnArm arm = draw_arm(family, rng, name);
    if (i == 0) {
      csv << "name";
      for (const auto& kv : arm.params) csv << "," << kv.first;
      csv << "\n";
    }
    std::ofstream(fs::path(dir) / (arm.name + ".urdf")) << arm.urdf;
    const fs::path file = fs::path(dir) / (arm.name + ".yaml");
    std::ofstream(file) << arm.robot_file;
    csv << arm.name;
    for (const auto& kv : arm.params) csv << "," << num(kv.second);
    csv << "\n";
    files.push_back(file.string());
  }
  return files;
}

}  // namespace c2g
