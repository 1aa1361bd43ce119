#include "c2g/protocol/types.hpp"

#include <iterator>

namespace c2g {

namespace {
// Index = WireStatus value = wire value (idl/c2g.idl).
constexpr const char* kStatusNames[] = {
    "ok",          "start_in_collision", "goal_in_collision", "out_of_limits",  "unreachable", "no_solution",
    "bad_request", "unknown_workspace",  "timeout",           "internal_error", "busy"};
static_assert(std::size(kStatusNames) == static_cast<std::size_t>(WireStatus::STATUS_BUSY) + 1, "one name per status");
}  // namespace

const char* wire_status_name(WireStatus s) {
  const auto i = static_cast<std::size_t>(s);
  return i < std::size(kStatusNames) ? kStatusNames[i] : "internal_error";
}

bool wire_status_from_name(const std::string& name, WireStatus* out) {
  for (std::size_t i = 0; i < std::size(kStatusNames); ++i) {
    if (name == kStatusNames[i]) {
      *out = static_cast<WireStatus>(i);
      return true;
    }
  }
  return false;
}

}  // namespace c2g
