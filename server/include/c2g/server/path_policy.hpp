#pragma once
// Which server-side files a load request may name (allow_paths): only regular files under the configured root
// folders, named by an absolute path without "..", whose real location (symlinks resolved) is still under a root.
#include <cstdint>
#include <string>
#include <vector>

namespace c2g::server {

// Reads the file `requested` names if the policy allows it. The file is opened first and its real path then
// checked through the open descriptor, so a symlink swapped in between cannot redirect the read. Throws
// InputError saying why a path is refused (it never lists the roots to the requester), or why the file cannot be
// read (missing, not a regular file, empty, above kMaxInputBytes).
std::vector<uint8_t> read_under_roots(const std::string& requested, const std::vector<std::string>& roots);

// Checks the configured roots at start-up: each must be an existing directory. Returns their canonical paths;
// throws std::runtime_error naming the bad root.
std::vector<std::string> canonical_roots(const std::vector<std::string>& roots);

}  // namespace c2g::server
