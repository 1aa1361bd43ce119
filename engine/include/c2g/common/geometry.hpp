#pragma once
// Small exact geometry shared by the robots and the collision checker.
#include <Eigen/Core>

namespace c2g {

// Squared distance between segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection, 5.1.9).
double segment_segment_distance2(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                                 const Eigen::Vector3d& q2);

}  // namespace c2g
