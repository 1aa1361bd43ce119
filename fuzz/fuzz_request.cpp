// The server's request handler: fuzz bytes are a CDR-encoded c2g::msg::Request (what a DDS reader hands the
// server), decoded by the generated type support and handled as server.cpp's handle() does: the protocol's
// conversions (wire::upload_of), then PlanningService::load / plan / cmap / drop. Every reply must carry a status
// of the contract and, when not ok, a message. A workspace_id of "preloaded" names a planar2 workspace loaded at
// start-up (so plan and cmap requests reach the planners without a matching content hash in the seed). Planner
// budgets are capped at 20 ms and requests at 8 goals to keep executions fast. Seeds: fuzz_request_seeds writes
// valid load, plan, cmap and drop requests.
#include <spdlog/spdlog.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "c2g/msg/c2gPubSubTypes.h"
#include "c2g/protocol/type_support.hpp"
#include "c2g/protocol/wire.hpp"
#include "c2g/server/planning_service.hpp"
#include "c2g/workspace/workspace_source.hpp"
#include "fuzz_util.hpp"
#include "request_mapping.hpp"

using namespace c2g;
using namespace c2g::server;

namespace {

constexpr std::size_t kMaxGoals = 8;

server::ServiceOptions options() {
  server::ServiceOptions o;
  o.robots_dir = fuzz::source_path("models/robots");
  o.models_dir = fuzz::source_path("models");
  o.default_timeout_s = 0.02;
  o.max_timeout_s = 0.02;
  o.cache_bytes = 64u << 20;
  return o;
}

WorkspaceUpload preload_upload() {
  WorkspaceUpload up;
  up.robot = "planar2";
  up.name = "preload.pgm";
  up.data = read_file_bytes(fuzz::source_path("fuzz/corpus/image/block_32.pgm"));
  up.mpp = 1.0 / 32;
  return up;
}

void check(Status s, const std::string& message) {
  const int v = static_cast<int>(s);
  if (v < 0 || v > static_cast<int>(Status::kBusy)) std::abort();
  if (s != Status::kOk && message.empty()) {
    std::fprintf(stderr, "fuzz: status %s without a message\n", to_string(s));
    std::abort();
  }
}

bool decode(const uint8_t* data, size_t size, msg::Request* req) {
  static dds::CheckedType<msg::RequestPubSubType> type;  // the server's type support (protocol/src/dds.cpp)
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(size));
  if (size > 0) std::memcpy(payload.data, data, size);
  payload.length = static_cast<uint32_t>(size);
  return type.deserialize(&payload, req);
}

PlanningService& service() {
  static PlanningService s(options(), "fuzz");
  return s;
}

}  // namespace

// Before the first input (outside libFuzzer's per-input timeout): the C-map tables of the seeds' robots and grids
// (seconds each under the sanitizers) are built by loading every seed load request once.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  spdlog::set_level(spdlog::level::warn);
  for (const auto& e : std::filesystem::directory_iterator(fuzz::source_path("fuzz/corpus/request"))) {
    const auto bytes = read_file_bytes(e.path().string());
    msg::Request req;
    if (decode(bytes.data(), bytes.size(), &req) && req.kind() == msg::RequestKind::KIND_LOAD_WORKSPACE)
      service().load(wire::upload_of(std::move(req)));
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static PlanningService& service = ::service();
  static const WorkspaceUpload preload = preload_upload();
  msg::Request req;
  if (!decode(data, size, &req)) return 0;  // not a Request: the DDS reader drops it

  // The preloaded workspace may have been dropped or evicted by an earlier input: load it again.
  const LoadOutcome pre = service.load(preload);
  if (pre.status != Status::kOk) std::abort();
  if (req.workspace_id() == "preloaded") req.workspace_id(pre.workspace_id);

  fuzz::expect_clean([&] {
    switch (req.kind()) {
      case msg::RequestKind::KIND_LOAD_WORKSPACE: {
        const LoadOutcome o = service.load(wire::upload_of(std::move(req)));
        check(o.status, o.message);
        return;
      }
      case msg::RequestKind::KIND_PLAN: {
        GoalsQuery q = server::query_of(req);  // the server's own mapping (timing and settings included)
        if (q.goals.size() > kMaxGoals) q.goals.resize(kMaxGoals);
        const PlanOutcome o = service.plan(q);
        check(o.status, o.message);
        if (o.status != Status::kBadRequest && o.status != Status::kUnknownWorkspace &&
            o.results.size() != q.goals.size())
          std::abort();
        for (const auto& r : o.results) check(r.status, r.message);
        return;
      }
      case msg::RequestKind::KIND_CMAP: {
        const CMapOutcome o = service.cmap(req.workspace_id());
        check(o.status, o.message);
        return;
      }
      case msg::RequestKind::KIND_DROP_WORKSPACE:
        service.drop(req.workspace_id());
        return;
    }
  });
  return 0;
}
