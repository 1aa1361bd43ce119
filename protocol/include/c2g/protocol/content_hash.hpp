#pragma once
// The one content-hash recipe of the protocol: workspace ids (computed by the server) and the routing keys of
// uploads (computed by every client) hash the same canonical form of an upload, written out in docs/service.md
// ("Workspace ids and routing keys") so that a client of any DDS vendor computes the same keys.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "c2g/protocol/types.hpp"

namespace c2g {

// `kind` when given, else from the file name: .bt/.ot -> octomap, .depth.png/_depth.png -> depth, else image.
std::string resolve_workspace_kind(const std::string& kind, const std::string& name);

// What determines the workspace: the kind resolved, zeros replaced by their defaults where zero is not valid, the
// fields the kind does not use set to zero (each field's used_by, c2g/params/workspace_params.hpp: image: mpp,
// threshold, extrude; depth: fx ... max_range; octomap: none), and -0.0 as 0.0 (an unset base hashes as zeros).
WorkspaceParams canonical_params(const WorkspaceParams& p, const std::string& name);

// "ws-" + 32 hex digits: the id of the workspace that `robot_text` (the robot file's text) and `bytes` make with
// the canonical parameters `canon`.
std::string workspace_id(const std::string& robot_text, const WorkspaceParams& canon,
                         const std::vector<uint8_t>& bytes);

// What identifies an upload's robot in ids and keys: `robot_text` (the robot file's text, or the robot's name), then,
// for an inline robot with files, each file's name and SHA-256 in name order (a new mesh is a new robot).
std::string robot_identity(const WorkspaceUpload& up, const std::string& robot_text);

// "up-" + 32 hex digits: the routing key of an upload (robot_yaml, or the robot name when there is no text;
// canonical parameters; data bytes and path). The same upload gives the same key in every client.
std::string upload_key(const WorkspaceUpload& up);

// Lower-case hex SHA-256 (OpenSSL's libcrypto).
std::string sha256_hex(const void* data, std::size_t n);

}  // namespace c2g
