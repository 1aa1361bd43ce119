#pragma once
// Outcome of a planning call: the one Status of every layer (c2g/params/status.hpp), and the error of bad input.
#include <stdexcept>
#include <string>

#include "c2g/params/status.hpp"

namespace c2g {

// Thrown at the edges (file loading, argument parsing) and turned into a Status by callers.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace c2g
