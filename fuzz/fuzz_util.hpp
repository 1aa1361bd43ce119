#pragma once
// Shared by the fuzz harnesses: the shipped robots (read once from the source tree) and the rule every harness
// enforces. A decoder given outside bytes may refuse them only with InputError (a message in field terms); any
// other exception, a crash or a sanitizer report is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "c2g/common/status.hpp"
#include "c2g/robot/robot_model.hpp"

namespace c2g::fuzz {

inline std::string source_path(const std::string& rel) { return std::string(C2G_SOURCE_DIR) + "/" + rel; }

inline std::shared_ptr<RobotModel> shipped_robot(const std::string& name) {
  return load_robot(source_path("models/robots/" + name + ".yaml"));
}

// Runs f; InputError is the one accepted refusal, with a non-empty message.
template <typename F>
void expect_clean(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    if (std::string(e.what()).empty()) {
      std::fprintf(stderr, "fuzz: InputError without a message\n");
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: escaped exception (not InputError): %s\n", e.what());
    std::abort();
  }
}

}  // namespace c2g::fuzz
