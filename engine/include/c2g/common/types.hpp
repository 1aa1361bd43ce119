#pragma once
#include <Eigen/Core>
#include <functional>
#include <vector>

namespace c2g {

// Asked now and then by long loops below the planners (C-map building, components, the unreachability proof): true
// means stop now. The planners' Termination (planning/planner.hpp) is one; an empty function never stops.
using StopCheck = std::function<bool()>;

// A joint configuration in radians, one entry per joint.
using Config = Eigen::VectorXd;
using Path = std::vector<Config>;

// The largest coordinate or length we accept from outside (metres; radians in robot files). Beyond it the geometry
// libraries overflow: a robot base at 1e180 m made OctoMap's bounding box infinite, and an image at 1e308 m per
// pixel gave FCL's box tree infinite boxes (both found by fuzzing). Inputs past it are refused, not clamped.
constexpr double kMaxCoordinate = 1e6;

// Sum of Euclidean joint-space distances between consecutive waypoints (radians), as in the contract.
double path_length(const Path& path);

}  // namespace c2g
