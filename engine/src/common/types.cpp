#include "c2g/common/types.hpp"

namespace c2g {

double path_length(const Path& path) {
  double len = 0;
  for (std::size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
  return len;
}

}  // namespace c2g
