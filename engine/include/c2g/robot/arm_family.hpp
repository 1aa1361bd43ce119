#pragma once
// Randomly drawn serial arms, written as a URDF and a robot file each (the files a user brings): the training data
// of the models that serve any arm of a joint count (models/joints-2, models/joints-3), and the held-out arms they
// are measured on. Two layouts:
//   2 joints: planar (vertical axes, links in z = 0) over an overhead image, base at (0.5, 0.5);
//   3 joints: a column on a table, yaw, then two pitch joints whose axes may be tilted (oblique), base at (0.5, 0.5,
//   0).
// Either may carry a wrist link after the planned joints on a joint held at a fixed angle, and an elbow offset.
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace c2g {

// Ranges of one family (metres, radians); each arm draws every parameter uniformly in its range.
struct ArmFamily {
  int joints = 2;
  double length_lo, length_hi;  // first link
  double length2_lo, length2_hi;
  double reach_max;  // links and wrist together at most this (lengths are scaled down to fit the 1 m workspace)
  double radius_lo, radius_hi;
  double offset_max;   // sideways offset of the elbow from the first link's end
  double tilt_share;   // 3 joints: share of arms whose pitch axes are tilted ...
  double tilt_max;     // ... by up to this about the link (oblique axes)
  double wrist_share;  // share of arms with a wrist link on a fixed joint after the planned ones
  double wrist_max;    // its length
  double range_lo;     // each end of a turning joint's range is drawn in [range_lo, pi] from 0
  double column_lo, column_hi, column_radius_lo, column_radius_hi;            // 3 joints
  double shoulder_min_lo, shoulder_min_hi, shoulder_max_lo, shoulder_max_hi;  // 3 joints: pitch range
  double elbow_lo, elbow_hi;                                                  // 3 joints: elbow ends
};

// The training ranges, or the held-out ones (wider in every parameter); throws InputError unless joints is 2 or 3.
ArmFamily arm_family(int joints, bool held_out);

struct DrawnArm {
  std::string name;
  std::string urdf;                      // URDF text
  std::string robot_file;                // robot file text; its `urdf:` key is `<name>.urdf`
  std::map<std::string, double> params;  // what was drawn (for tables and plots): l1, l2, r1, r2, reach, ...
};

// One arm from `rng`.
DrawnArm draw_arm(const ArmFamily& family, std::mt19937_64& rng, const std::string& name);

// Arms number 0..count-1 of the stream `seed` into `dir` (<name>.urdf, <name>.yaml and arms.csv with the
// parameters); returns the robot files' paths. The same (family, seed) always gives the same arms.
std::vector<std::string> write_arms(const ArmFamily& family, std::uint64_t seed, int count, const std::string& dir,
                                    const std::string& prefix = "arm");

}  // namespace c2g
