#pragma once
// The options of a plan's timing (docs/contract.md, "Timing"): one row each, in the order of idl/c2g.idl's
// TimingRequest after `enabled`.
#include "c2g/params/field.hpp"

// clang-format off
#define C2G_TIMING_FIELDS(X)                                                                                         \
  X(double, velocity_scaling, 1.0, "", "", "velocity scaling", "fraction of each joint's max_velocity, in (0, 1]", \
    true)                                                                                                          \
  X(double, acceleration_scaling, 1.0, "", "", "acceleration scaling",                                             \
    "fraction of each joint's max_acceleration, in (0, 1]", true)                                                  \
  X(double, sample_period, 0.01, "", "s", "sample period", "time between samples", true)                           \
  X(double, path_tolerance, 0.01, "", "rad", "path tolerance",                                                     \
    "how far a corner's blend may pass from the corner (0: stop at corners)", false)
// clang-format on

namespace c2g {

struct TimingOptions {
  C2G_TIMING_FIELDS(C2G_PARAM_MEMBER)
};

C2G_FIELD_VISITORS(TimingOptions, C2G_TIMING_FIELDS)

}  // namespace c2g
