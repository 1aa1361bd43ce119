#pragma once
#include <Eigen/Core>
#include <vector>

namespace c2g {

// A joint configuration in radians, one entry per joint.
using Config = Eigen::VectorXd;
using Path = std::vector<Config>;

// Sum of Euclidean joint-space distances between consecutive waypoints (radians), as in the contract.
double path_length(const Path& path);

}  // namespace c2g
