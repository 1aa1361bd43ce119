#pragma once
// Plain types of the c2g service protocol, with no DDS in them: a workspace upload and its parameters, one goal's
// result, a server's status; the status of a reply is c2g/params/status.hpp's. The client's public API and the server
// both speak these; c2g/protocol/wire.hpp converts them to and from the IDL types (idl/c2g.idl). docs/service.md gives
// the meaning of every field, docs/contract.md the statuses.
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "c2g/params/plan_result.hpp"
#include "c2g/params/robot_params.hpp"
#include "c2g/params/status.hpp"
#include "c2g/params/timing_params.hpp"
#include "c2g/params/workspace_params.hpp"

namespace c2g {

// How the workspace bytes become a workspace: the fields of idl/c2g.idl's WorkspaceSource other than the bytes. The
// source's parameters and their defaults are the rows of c2g/params/workspace_params.hpp; on the wire a zero in a
// field whose zero is not valid (mpp, threshold, depth_resolution, max_range) means its default, and a field the
// kind does not use is ignored (docs/service.md, "Workspace ids").
// The robot source's rows (c2g/params/robot_params.hpp: the base) come with them.
struct WorkspaceParams : SourceParams, RobotSourceParams {
  std::string kind;  // image | depth | octomap | "" (guessed from the file name)
};

// What to load: a robot (by name on the server, or its file's text) and a workspace (inline bytes, or a path the
// server reads), with the parameters above.
// A file an inline robot file names (its URDF, a mesh), by its path from the robot file's folder's parent
// ("robots/meshes/forearm.stl"; idl/c2g.idl's RobotFile).
struct RobotFile {
  std::string name;
  std::vector<uint8_t> data;
};

struct WorkspaceUpload : WorkspaceParams {
  std::string robot;                   // robot file name on the server (e.g. "planar2"), or
  std::string robot_yaml;              // the robot file's text (wins over `robot`), with
  std::vector<RobotFile> robot_files;  // the URDF and meshes it names (robot_file_assets() lists them)
  std::string name;                    // file name (kind guessing and messages)
  std::vector<uint8_t> data;
  std::string path;
};

// Timing of a plan's verified path (docs/contract.md, "Timing"): on or off, and the options of
// c2g/params/timing_params.hpp. On the wire a scaling or a sample period of 0 means its default (a peer that leaves
// the fields zeroed).
struct TimingParams : TimingOptions {
  bool enabled = false;
};

// The result of planning one goal (c2g/params/plan_result.hpp), with its arrays as rows: the trajectory one row
// per configuration (start ... goal, exactly), the timed samples one row per sample time.
using Rows = std::vector<std::vector<double>>;
using TimedSamples = BasicTimed<Rows>;
using GoalResult = BasicPlanResult<Rows, Rows>;

// One server's announcement on the status topic.
struct ServerStatus {
  struct CacheEntry {
    std::string workspace_id, robot, description;
    uint64_t bytes = 0, hits = 0;
  };
  std::string server_id, version, host;
  uint32_t protocol = 0;  // the server's protocol version (idl/c2g.idl's PROTOCOL_VERSION)
  uint32_t pid = 0;
  double uptime_s = 0;
  bool accepting = false;  // false while shutting down
  uint32_t workers = 0;
  uint64_t requests = 0, replies_ok = 0, replies_error = 0, duplicates = 0, foreign = 0;
  uint64_t cache_hits = 0, cache_misses = 0, cache_evictions = 0, cache_bytes = 0, cache_capacity_bytes = 0;
  std::vector<CacheEntry> cache;  // most recently used first
  std::vector<std::string> robots, planners;
  double default_timeout_s = 0;  // planner budget per goal of a request that gives none (0: not announced)
  double max_timeout_s = 0;      // a request's time from its arrival, all goals together (0: not announced)
};

}  // namespace c2g
