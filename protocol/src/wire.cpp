#include "c2g/protocol/wire.hpp"

namespace c2g::wire {

// Every status of c2g/params/status.hpp has the value of the IDL enumerator its row names, so that the wire value is
// the enumerator's index both ways: a row without its IDL enumerator fails to compile; an IDL enumerator without a
// row (a newer peer's) reads as internal_error (from_wire).
#define C2G_SAME_STATUS(e, name, idl)                                              \
  static_assert(static_cast<int>(msg::Status::idl) == static_cast<int>(Status::e), \
                "status '" name "' differs from idl/c2g.idl's " #idl);
C2G_STATUSES(C2G_SAME_STATUS)
#undef C2G_SAME_STATUS

msg::Status to_wire(Status s) { return static_cast<msg::Status>(static_cast<int>(s)); }

Status from_wire(msg::Status s) {
  const int v = static_cast<int>(s);
  if (v < 0 || v >= static_cast<int>(kStatusCount)) return Status::kInternalError;
  return static_cast<Status>(v);
}

msg::Vector to_wire(const std::vector<double>& v) {
  msg::Vector out;
  out.v(v);
  return out;
}

void put_upload(const WorkspaceUpload& up, msg::Request* req) {
  req->robot(up.robot);
  req->robot_yaml(up.robot_yaml);
  req->robot_files().clear();
  for (const auto& f : up.robot_files) {
    msg::RobotFile w;
    w.name(f.name);
    w.data(f.data);
    req->robot_files().push_back(std::move(w));
  }
  msg::WorkspaceSource& s = req->source();
  s.kind(up.kind);
  s.name(up.name);
  s.data(up.data);
  s.path(up.path);
#define C2G_PUT(type, name, ...) s.name(up.name);
  C2G_WORKSPACE_SOURCE_FIELDS(C2G_PUT)
#undef C2G_PUT
  // Optional vectors: has_<name> and <name> (zeros when unset).
#define C2G_PUT(type, name, ...)     \
  s.has_##name(up.name.has_value()); \
  s.name(up.name.value_or(::c2g::Vec3{}));
  C2G_ROBOT_SOURCE_FIELDS(C2G_PUT)
#undef C2G_PUT
}

WorkspaceUpload upload_of(msg::Request&& req) {
  WorkspaceUpload up;
  up.robot = req.robot();
  up.robot_yaml = req.robot_yaml();
  for (auto& f : req.robot_files()) up.robot_files.push_back({f.name(), std::move(f.data())});
  msg::WorkspaceSource& s = req.source();
  up.kind = s.kind();
  up.name = s.name();
  up.data = std::move(s.data());
  up.path = s.path();
#define C2G_GET(type, name, ...) up.name = s.name();
  C2G_WORKSPACE_SOURCE_FIELDS(C2G_GET)
#undef C2G_GET
  zeros_to_defaults(static_cast<SourceParams*>(&up));
#define C2G_GET(type, name, ...) \
  if (s.has_##name()) up.name = s.name();
  C2G_ROBOT_SOURCE_FIELDS(C2G_GET)
#undef C2G_GET
  return up;
}

msg::TimingRequest to_wire(const TimingParams& t) {
  msg::TimingRequest w;
  w.enabled(t.enabled);
#define C2G_PUT(type, name, ...) w.name(t.name);
  C2G_TIMING_FIELDS(C2G_PUT)
#undef C2G_PUT
  return w;
}

TimingParams from_wire(const msg::TimingRequest& w) {
  TimingParams t;
  t.enabled = w.enabled();
#define C2G_GET(type, name, ...) t.name = w.name();
  C2G_TIMING_FIELDS(C2G_GET)
#undef C2G_GET
  zeros_to_defaults(&t);
  return t;
}

namespace {
void put_rows(const std::vector<std::vector<double>>& rows, std::vector<msg::Vector>* out) {
  out->reserve(rows.size());
  for (const auto& r : rows) out->push_back(to_wire(r));
}
std::vector<std::vector<double>> rows_of(const std::vector<msg::Vector>& w) {
  std::vector<std::vector<double>> out;
  out.reserve(w.size());
  for (const auto& v : w) out.push_back(v.v());
  return out;
}
}  // namespace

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
  if (g.timed) {
    msg::TimedTrajectory w;
    w.duration(g.timed->duration);
    w.t(g.timed->t);
    put_rows(g.timed->q, &w.q());
    put_rows(g.timed->qd, &w.qd());
    put_rows(g.timed->qdd, &w.qdd());
    out.timed().push_back(std::move(w));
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
  if (!r.timed().empty()) {
    const msg::TimedTrajectory& w = r.timed().front();
    g.timed = TimedSamples{w.duration(), w.t(), rows_of(w.q()), rows_of(w.qd()), rows_of(w.qdd())};
  }
  return g;
}

msg::ServerStatus to_wire(const ServerStatus& s) {
  msg::ServerStatus st;
  st.server_id(s.server_id);
  st.protocol(s.protocol);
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
  st.default_timeout_s(s.default_timeout_s);
  st.max_timeout_s(s.max_timeout_s);
  return st;
}

ServerStatus from_wire(const msg::ServerStatus& st) {
  ServerStatus s;
  s.server_id = st.server_id();
  s.protocol = st.protocol();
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
  s.default_timeout_s = st.default_timeout_s();
  s.max_timeout_s = st.max_timeout_s();
  return s;
}

}  // namespace c2g::wire
