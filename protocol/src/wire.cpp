#include "c2g/protocol/wire.hpp"

namespace c2g::wire {

static_assert(static_cast<int>(msg::Status::STATUS_OK) == static_cast<int>(WireStatus::STATUS_OK) &&
                  static_cast<int>(msg::Status::STATUS_INTERNAL_ERROR) ==
                      static_cast<int>(WireStatus::STATUS_INTERNAL_ERROR) &&
                  static_cast<int>(msg::Status::STATUS_BUSY) == static_cast<int>(WireStatus::STATUS_BUSY),
              "WireStatus follows the order of idl/c2g.idl's Status");

msg::Status to_wire(WireStatus s) { return static_cast<msg::Status>(static_cast<int>(s)); }

WireStatus from_wire(msg::Status s) {
  const int v = static_cast<int>(s);
  if (v < 0 || v > static_cast<int>(WireStatus::STATUS_BUSY)) return WireStatus::STATUS_INTERNAL_ERROR;
  return static_cast<WireStatus>(v);
}

msg::Vector to_wire(const std::vector<double>& v) {
  msg::Vector out;
  out.v(v);
  return out;
}

void put_upload(const WorkspaceUpload& up, msg::Request* req) {
  req->robot(up.robot);
  req->robot_yaml(up.robot_yaml);
  msg::WorkspaceSource& s = req->source();
  s.kind(up.kind);
  s.name(up.name);
  s.data(up.data);
  s.path(up.path);
  s.mpp(up.mpp);
  s.threshold(up.threshold);
  s.extrude(up.extrude);
  s.fx(up.fx);
  s.fy(up.fy);
  s.cx(up.cx);
  s.cy(up.cy);
  s.cam_pos(up.cam_pos);
  s.cam_rpy(up.cam_rpy);
  s.depth_resolution(up.depth_resolution);
  s.max_range(up.max_range);
  s.has_base(up.has_base);
  s.base(up.base);
}

WorkspaceUpload upload_of(msg::Request&& req) {
  WorkspaceUpload up;
  up.robot = req.robot();
  up.robot_yaml = req.robot_yaml();
  msg::WorkspaceSource& s = req.source();
  up.kind = s.kind();
  up.name = s.name();
  up.data = std::move(s.data());
  up.path = s.path();
  up.mpp = s.mpp();
  up.threshold = s.threshold();
  up.extrude = s.extrude();
  up.fx = s.fx();
  up.fy = s.fy();
  up.cx = s.cx();
  up.cy = s.cy();
  up.cam_pos = s.cam_pos();
  up.cam_rpy = s.cam_rpy();
  up.depth_resolution = s.depth_resolution();
  up.max_range = s.max_range();
  up.has_base = s.has_base();
  up.base = s.base();
  return up;
}

msg::PlanResult to_wire(const GoalResult& g) {
  msg::PlanResult out;
  out.status(to_wire(g.status));
  out.message(g.message);
  out.planner(g.planner);
  out.trajectory().reserve(g.trajectory.size());
  for (const auto& q : g.trajectory) out.trajectory().push_back(to_wire(q));
  out.length(g.length);
  out.verified(g.verified);
  out.repaired(g.repaired);
  for (const auto& [name, ms] : g.time_ms) {
    msg::Timing t;
    t.name(name);
    t.ms(ms);
    out.time_ms().push_back(std::move(t));
  }
  return out;
}

GoalResult from_wire(const msg::PlanResult& r) {
  GoalResult g;
  g.status = from_wire(r.status());
  g.message = r.message();
  g.planner = r.planner();
  g.trajectory.reserve(r.trajectory().size());
  for (const auto& w : r.trajectory()) g.trajectory.push_back(w.v());
  g.length = r.length();
  g.verified = r.verified();
  g.repaired = r.repaired();
  for (const auto& t : r.time_ms()) g.time_ms[t.name()] = t.ms();
  return g;
}

msg::ServerStatus to_wire(const ServerStatus& s) {
  msg::ServerStatus st;
  st.server_id(s.server_id);
  st.version(s.version);
  st.host(s.host);
  st.pid(s.pid);
  st.uptime_s(s.uptime_s);
  st.accepting(s.accepting);
  st.workers(s.workers);
  st.requests(s.requests);
  st.replies_ok(s.replies_ok);
  st.replies_error(s.replies_error);
  st.duplicates(s.duplicates);
  st.foreign(s.foreign);
  st.cache_hits(s.cache_hits);
  st.cache_misses(s.cache_misses);
  st.cache_evictions(s.cache_evictions);
  st.cache_bytes(s.cache_bytes);
  st.cache_capacity_bytes(s.cache_capacity_bytes);
  for (const auto& e : s.cache) {
    msg::CacheEntry ce;
    ce.workspace_id(e.workspace_id);
    ce.robot(e.robot);
    ce.description(e.description);
    ce.bytes(e.bytes);
    ce.hits(e.hits);
    st.cache().push_back(std::move(ce));
  }
  st.robots(s.robots);
  st.planners(s.planners);
  return st;
}

ServerStatus from_wire(const msg::ServerStatus& st) {
  ServerStatus s;
  s.server_id = st.server_id();
  s.version = st.version();
  s.host = st.host();
  s.pid = st.pid();
  s.uptime_s = st.uptime_s();
  s.accepting = st.accepting();
  s.workers = st.workers();
  s.requests = st.requests();
  s.replies_ok = st.replies_ok();
  s.replies_error = st.replies_error();
  s.duplicates = st.duplicates();
  s.foreign = st.foreign();
  s.cache_hits = st.cache_hits();
  s.cache_misses = st.cache_misses();
  s.cache_evictions = st.cache_evictions();
  s.cache_bytes = st.cache_bytes();
  s.cache_capacity_bytes = st.cache_capacity_bytes();
  for (const auto& ce : st.cache())
    s.cache.push_back({ce.workspace_id(), ce.robot(), ce.description(), ce.bytes(), ce.hits()});
  s.robots = st.robots();
  s.planners = st.planners();
  return s;
}

}  // namespace c2g::wire
