#pragma once
// Exact distance between a line segment and an axis-aligned box: the near-contact half of the certified checks.
#include <Eigen/Core>

namespace c2g {

// Squared Euclidean distance between segment [a, b] and the box [lo, hi] (0 when they meet).
double segment_box_distance2(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& lo,
                             const Eigen::Vector3d& hi);

}  // namespace c2g
