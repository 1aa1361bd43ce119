#include "request_mapping.hpp"

#include "c2g/planning/planner.hpp"
#include "c2g/protocol/wire.hpp"
#include "c2g/server/engine_protocol.hpp"

namespace c2g::server {

namespace {
msg::Status wire_of(Status s) { return wire::to_wire(s); }

Config to_config(const std::vector<double>& v) {
  return Eigen::Map<const Config>(v.data(), static_cast<Eigen::Index>(v.size()));
}
}  // namespace

const char* kind_name(msg::RequestKind k) {
  switch (k) {
    case msg::RequestKind::KIND_LOAD_WORKSPACE:
      return "load";
    case msg::RequestKind::KIND_PLAN:
      return "plan";
    case msg::RequestKind::KIND_CMAP:
      return "cmap";
    case msg::RequestKind::KIND_DROP_WORKSPACE:
      return "drop";
  }
  return "?";
}

GoalsQuery query_of(const msg::Request& req) {
  GoalsQuery q;
  q.workspace_id = req.workspace_id();
  q.start = to_config(req.start().v());
  for (const auto& g : req.goals()) q.goals.push_back(to_config(g.v()));
  q.planner = req.planner();
  q.timeout_s = req.timeout_s();
  q.smooth = req.smooth();
  q.seed = req.seed();
  const TimingParams t = wire::from_wire(req.timing());
  q.timing = t.enabled;
  q.timing_options = to_timing_options(t);
  for (const auto& s : req.settings()) q.settings[s.name()] = s.value();
  return q;
}

void fill_plan(const PlanOutcome& o, msg::Reply* rep) {
  rep->status(wire_of(o.status));
  rep->message(o.message);
  rep->cache_hit(o.cache_hit);
  for (const auto& r : o.results) rep->results().push_back(wire::to_wire(to_goal_result(r)));
}

msg::Reply reply_to(const msg::Request& req, const std::string& server_id) {
  msg::Reply rep;
  rep.client_id(req.client_id());
  rep.request_id(req.request_id());
  rep.server_id(server_id);
  rep.kind(req.kind());
  rep.workspace_id(req.workspace_id());
  return rep;
}

void handle(PlanningService& service, msg::Request& req, msg::Reply* rep) {
  switch (req.kind()) {
    case msg::RequestKind::KIND_LOAD_WORKSPACE: {
      const LoadOutcome o = service.load(wire::upload_of(std::move(req)));
      rep->status(wire_of(o.status));
      rep->message(o.message);
      rep->workspace_id(o.workspace_id);
      rep->cache_hit(o.cache_hit);
      rep->load_ms(o.load_ms);
      return;
    }
    case msg::RequestKind::KIND_PLAN:  // queued in chunks by dispatch(); here for completeness
      fill_plan(service.plan(query_of(req)), rep);
      return;
    case msg::RequestKind::KIND_CMAP: {
      const CMapOutcome o = service.cmap(req.workspace_id());
      rep->status(wire_of(o.status));
      rep->message(o.message);
      rep->cache_hit(o.status == Status::kOk);
      rep->cmap_shape(std::vector<int32_t>(o.cmap.n.begin(), o.cmap.n.end()));
      rep->cmap_cells(o.cmap.cells);
      for (const auto& l : o.cmap.limits) {
        rep->cmap_min().push_back(l.min);
        rep->cmap_max().push_back(l.max);
      }
      return;
    }
    case msg::RequestKind::KIND_DROP_WORKSPACE:
      rep->status(wire_of(service.drop(req.workspace_id())));
      return;
  }
  rep->status(msg::Status::STATUS_BAD_REQUEST);
  rep->message("unknown request kind");
}

void fill_status(const PlanningService& service, ServerStatus* st) {
  const CacheStats cs = service.cache_stats();
  st->cache_hits = cs.hits;
  st->cache_misses = cs.misses;
  st->cache_evictions = cs.evictions;
  st->cache_bytes = cs.bytes;
  st->cache_capacity_bytes = cs.capacity;
  for (const auto& e : cs.entries) st->cache.push_back({e.id, e.robot, e.description, e.bytes, e.hits});
  st->robots = service.robot_names();
  st->planners = planner_names();
  st->default_timeout_s = service.options().default_timeout_s;
  st->max_timeout_s = service.options().max_timeout_s;
}

}  // namespace c2g::server
