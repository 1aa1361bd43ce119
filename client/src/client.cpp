#include "c2g/client/client.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include "c2g/client/sha256.hpp"
#include "c2g/msg/c2gPubSubTypes.h"

namespace c2g {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using msg::Reply;
using msg::Request;

const char* wire_status_name(WireStatus s) {
  switch (s) {
    case WireStatus::STATUS_OK:
      return "ok";
    case WireStatus::STATUS_START_IN_COLLISION:
      return "start_in_collision";
    case WireStatus::STATUS_GOAL_IN_COLLISION:
      return "goal_in_collision";
    case WireStatus::STATUS_OUT_OF_LIMITS:
      return "out_of_limits";
    case WireStatus::STATUS_UNREACHABLE:
      return "unreachable";
    case WireStatus::STATUS_NO_SOLUTION:
      return "no_solution";
    case WireStatus::STATUS_BAD_REQUEST:
      return "bad_request";
    case WireStatus::STATUS_UNKNOWN_WORKSPACE:
      return "unknown_workspace";
    case WireStatus::STATUS_TIMEOUT:
      return "timeout";
    case WireStatus::STATUS_INTERNAL_ERROR:
      return "internal_error";
  }
  return "internal_error";
}

namespace {

constexpr double kServerStaleS = 3.0;  // servers publish their status every second

std::string random_id() {
  std::random_device rd;
  std::mt19937_64 rng((uint64_t(rd()) << 32) ^ rd() ^ uint64_t(::getpid()) ^
                      uint64_t(Clock::now().time_since_epoch().count()));
  std::ostringstream os;
  os << std::hex << rng() << rng();
  return os.str().substr(0, 24);
}

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

void hash_double(Sha256& h, double v) { h.update(&v, sizeof v); }

}  // namespace

std::string upload_key(const WorkspaceUpload& up) {
  Sha256 h;
  h.update("c2g-upload-v1");
  for (const std::string* s : {&up.robot, &up.robot_yaml, &up.kind, &up.name, &up.path}) {
    uint64_t n = s->size();
    h.update(&n, sizeof n);
    h.update(*s);
  }
  for (double v : {up.mpp, double(up.threshold), up.extrude, up.fx, up.fy, up.cx, up.cy, up.depth_resolution,
                   up.max_range, double(up.has_base)}) {
    hash_double(h, v);
  }
  for (int i = 0; i < 3; ++i) {
    hash_double(h, up.cam_pos[i]);
    hash_double(h, up.cam_rpy[i]);
    hash_double(h, up.base[i]);
  }
  h.update(up.data.data(), up.data.size());
  return "up-" + h.hex_digest().substr(0, 32);
}

struct Client::Impl {
  fdds::DomainParticipant* participant = nullptr;
  fdds::Topic* req_topic = nullptr;
  fdds::Topic* rep_topic = nullptr;
  fdds::Topic* status_topic = nullptr;
  fdds::Publisher* pub = nullptr;
  fdds::Subscriber* sub = nullptr;
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reply_reader = nullptr;
  fdds::DataReader* status_reader = nullptr;
  std::string client_id;

  struct WriterListener : public fdds::DataWriterListener {
    Impl* impl;
    void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
      std::lock_guard<std::mutex> lk(impl->mu);
      impl->writer_matched = s.current_count;
      impl->cv.notify_all();
    }
  } writer_listener;

  // A request writer in one server's partition (created on first use, kept while the client lives).
  struct RoutedWriter : public fdds::DataWriterListener {
    Impl* impl = nullptr;
    fdds::Publisher* pub = nullptr;
    fdds::DataWriter* writer = nullptr;
    int matched = 0;  // guarded by impl->mu
    void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
      std::lock_guard<std::mutex> lk(impl->mu);
      matched = s.current_count;
      impl->cv.notify_all();
    }
  };
  std::map<std::string, std::unique_ptr<RoutedWriter>> routed;  // by server id

  mutable std::mutex mu;
  std::condition_variable cv;
  int writer_matched = 0;
  int reader_matched = 0;
  uint64_t next_request = 1;
  std::atomic<uint64_t> foreign{0};
  std::map<uint64_t, std::optional<Reply>> pending;
  std::map<std::string, ServerInfo> servers;                       // by server_id
  std::map<fdds::InstanceHandle_t, std::string> server_by_handle;  // to drop servers that went away
  std::map<std::string, std::string> ws_server;                    // workspace id -> server that loaded it
  std::map<std::string, WorkspaceUpload> uploads;                  // workspace id -> upload, for re-sends

  // One listener per reader (not a pointer comparison): callbacks may run inside create_datareader(), before
  // the reader pointer is assigned.
  struct ReplyListener : public fdds::DataReaderListener {
    Impl* impl;
    void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& s) override {
      std::lock_guard<std::mutex> lk(impl->mu);
      impl->reader_matched = s.current_count;
      impl->cv.notify_all();
    }
    void on_data_available(fdds::DataReader* r) override { impl->take_replies(r); }
  } reply_listener;

  struct StatusListener : public fdds::DataReaderListener {
    Impl* impl;
    void on_data_available(fdds::DataReader* r) override { impl->take_status(r); }
  } status_listener;

  void take_replies(fdds::DataReader* r) {
    fdds::SampleInfo info;
    Reply rep;
    while (r->take_next_sample(&rep, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && rep.client_id() != client_id) ++foreign;
      if (info.valid_data && rep.client_id() == client_id) {
        std::lock_guard<std::mutex> lk(mu);
        auto it = pending.find(rep.request_id());
        if (it != pending.end() && !it->second) {
          it->second = std::move(rep);
          cv.notify_all();
        }
      }
      rep = Reply();
    }
  }

  void take_status(fdds::DataReader* r) {
    fdds::SampleInfo info;
    msg::ServerStatus st;
    while (r->take_next_sample(&st, &info) == ReturnCode_t::RETCODE_OK) {
      std::lock_guard<std::mutex> lk(mu);
      if (info.valid_data && st.accepting()) {
        server_by_handle[info.instance_handle] = st.server_id();
        servers[st.server_id()] = ServerInfo{st, Clock::now()};
      } else {
        // Disposed, writer gone, or shutting down: stop routing to it.
        std::string id = info.valid_data ? st.server_id() : server_by_handle[info.instance_handle];
        servers.erase(id);
      }
      cv.notify_all();
    }
  }

  // The writer for requests to `server_id` ("" = the default partition, read by every server), waiting (until
  // `until`) for it to match the server's partitioned reader. Called with lk held; releases it while creating.
  fdds::DataWriter* writer_for_locked(const std::string& server_id, std::unique_lock<std::mutex>& lk,
                                      Clock::time_point until) {
    if (server_id.empty()) return writer;
    auto it = routed.find(server_id);
    if (it == routed.end()) {
      auto rw = std::make_unique<RoutedWriter>();
      rw->impl = this;
      RoutedWriter* raw = rw.get();
      it = routed.emplace(server_id, std::move(rw)).first;
      lk.unlock();  // match callbacks may run inside create_datawriter() and take mu
      fdds::PublisherQos pq = fdds::PUBLISHER_QOS_DEFAULT;
      pq.partition().push_back(dds::server_partition(server_id).c_str());
      raw->pub = participant->create_publisher(pq);
      if (raw->pub) raw->writer = raw->pub->create_datawriter(req_topic, dds::rpc_writer_qos(), raw);
      lk.lock();
    }
    RoutedWriter* rw = it->second.get();
    if (rw->writer == nullptr) return writer;  // could not create: the default partition still reaches it
    cv.wait_until(lk, until, [&] { return rw->matched > 0; });
    return rw->writer;
  }

  // Caller holds mu.
  std::vector<std::string> live_servers_locked() const {
    std::vector<std::string> ids;
    auto now = Clock::now();
    for (const auto& [id, s] : servers) {
      if (std::chrono::duration<double>(now - s.seen).count() < kServerStaleS) ids.push_back(id);
    }
    return ids;
  }

  std::string route_locked(const std::string& key) const {
    auto live = live_servers_locked();
    if (live.empty()) return "";
    auto ws = ws_server.find(key);
    if (ws != ws_server.end() && std::find(live.begin(), live.end(), ws->second) != live.end()) return ws->second;
    std::string best;
    uint64_t best_score = 0;
    for (const auto& id : live) {
      uint64_t s = dds::rendezvous_score(id, key);
      if (best.empty() || s > best_score) best = id, best_score = s;
    }
    return best;
  }

  ~Impl() {
    if (participant) dds::delete_participant(participant);  // before `routed`: its listeners must outlive writers
  }
};

Client::Client(ClientOptions opt) : opt_(std::move(opt)), impl_(std::make_unique<Impl>()) {
  if (opt_.client_id.empty()) opt_.client_id = random_id();
  impl_->client_id = opt_.client_id;
  impl_->writer_listener.impl = impl_.get();
  impl_->reply_listener.impl = impl_.get();
  impl_->status_listener.impl = impl_.get();
}

Client::~Client() = default;

bool Client::connected() const {
  std::lock_guard<std::mutex> lk(impl_->mu);
  return impl_->writer_matched > 0 && impl_->reader_matched > 0 && !impl_->live_servers_locked().empty();
}

bool Client::connect(double timeout_s) {
  Impl& im = *impl_;
  if (im.participant == nullptr) {
    dds::ParticipantOptions po = opt_.dds;
    if (po.name == "c2g") po.name = "c2g-client-" + opt_.client_id;
    im.participant = dds::create_participant(po, &error_);
    if (!im.participant) return false;
    fdds::TypeSupport treq(new msg::RequestPubSubType());
    fdds::TypeSupport trep(new msg::ReplyPubSubType());
    fdds::TypeSupport tst(new msg::ServerStatusPubSubType());
    treq.register_type(im.participant);
    trep.register_type(im.participant);
    tst.register_type(im.participant);
    im.req_topic = im.participant->create_topic(dds::kRequestTopic, treq.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    im.rep_topic = im.participant->create_topic(dds::kReplyTopic, trep.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    im.status_topic = im.participant->create_topic(dds::kStatusTopic, tst.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    im.pub = im.participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    im.sub = im.participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (!im.req_topic || !im.rep_topic || !im.status_topic || !im.pub || !im.sub) {
      error_ = "cannot create DDS topics";
      return false;
    }
    // Every client reads every reply and keeps its own (take_replies). No content filter: Fast DDS's SQL filter
    // needs type objects (which other vendors reject), and with a filter of our own, Fast DDS 2.9's writer-side
    // filtering lost fragmented samples (> 64 kB) whenever another matched reader filtered them out (measured
    // here; eProsima/Fast-DDS issue #6017).
    fdds::TopicDescription* rep_desc = im.rep_topic;
    // Reply reader before the request writer: a server only answers once it has matched our reader.
    im.reply_reader = im.sub->create_datareader(rep_desc, dds::rpc_reader_qos(), &im.reply_listener);
    im.status_reader = im.sub->create_datareader(im.status_topic, dds::status_reader_qos(), &im.status_listener);
    im.writer = im.pub->create_datawriter(im.req_topic, dds::rpc_writer_qos(), &im.writer_listener);
    if (!im.reply_reader || !im.status_reader || !im.writer) {
      error_ = "cannot create DDS readers/writers";
      return false;
    }
  }
  std::unique_lock<std::mutex> lk(im.mu);
  auto ready = [&] {
    if (im.writer_matched == 0 || im.reader_matched == 0) return false;
    auto live = im.live_servers_locked();
    if (opt_.server_id.empty()) return !live.empty();
    return std::find(live.begin(), live.end(), opt_.server_id) != live.end();
  };
  if (!im.cv.wait_for(lk, std::chrono::duration<double>(timeout_s), ready)) {
    std::ostringstream os;
    os << "no c2g server on DDS domain " << dds::resolve_domain(opt_.dds.domain) << " within " << timeout_s
       << " s (request readers matched: " << im.writer_matched << ", reply writers matched: " << im.reader_matched
       << ", servers announced: " << im.live_servers_locked().size() << ")";
    error_ = os.str();
    return false;
  }
  return true;
}

std::vector<ServerInfo> Client::servers() const {
  std::lock_guard<std::mutex> lk(impl_->mu);
  std::vector<ServerInfo> out;
  for (const auto& id : impl_->live_servers_locked()) out.push_back(impl_->servers.at(id));
  return out;
}

uint64_t Client::foreign_replies() const { return impl_->foreign.load(); }

std::string Client::route(const std::string& key) const {
  std::lock_guard<std::mutex> lk(impl_->mu);
  return impl_->route_locked(key);
}

msg::Reply Client::call(msg::Request req, double timeout_s, const std::string& route_key) {
  Impl& im = *impl_;
  Reply timeout_reply;
  timeout_reply.client_id(opt_.client_id);
  timeout_reply.kind(req.kind());
  if (im.writer == nullptr) {
    timeout_reply.status(WireStatus::STATUS_INTERNAL_ERROR);
    timeout_reply.message("client is not connected (call connect() first)");
    return timeout_reply;
  }
  uint64_t rid;
  {
    std::lock_guard<std::mutex> lk(im.mu);
    rid = im.next_request++;
    im.pending.emplace(rid, std::nullopt);
  }
  req.client_id(opt_.client_id);
  req.request_id(rid);
  timeout_reply.request_id(rid);
  auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  auto resend = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt_.resend_interval_s));
  int sends = 0;
  std::unique_lock<std::mutex> lk(im.mu);
  while (true) {
    req.server_id(opt_.server_id.empty() ? im.route_locked(route_key) : opt_.server_id);
    auto until = std::min(deadline, Clock::now() + resend);
    fdds::DataWriter* w = im.writer_for_locked(req.server_id(), lk, until);
    lk.unlock();
    // write() copies the sample into the writer's history; it may block while the history is full.
    bool wrote = w->write(&req);
    ++sends;
    lk.lock();
    bool got = im.cv.wait_until(lk, until, [&] { return im.pending[rid].has_value(); });
    if (got) {
      Reply r = std::move(*im.pending[rid]);
      im.pending.erase(rid);
      return r;
    }
    if (Clock::now() >= deadline) {
      im.pending.erase(rid);
      std::ostringstream os;
      os << "no reply within " << timeout_s << " s (" << sends << " sends" << (wrote ? "" : ", last write failed")
         << ", servers known: " << im.live_servers_locked().size() << ")";
      timeout_reply.status(WireStatus::STATUS_TIMEOUT);
      timeout_reply.message(os.str());
      return timeout_reply;
    }
  }
}

namespace {
msg::WorkspaceSource to_wire(const WorkspaceUpload& up) {
  msg::WorkspaceSource s;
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
  return s;
}

LoadReply to_load_reply(const Reply& r, double rt_ms) {
  LoadReply out;
  out.status = r.status();
  out.message = r.message();
  out.workspace_id = r.workspace_id();
  out.server_id = r.server_id();
  out.cache_hit = r.cache_hit();
  out.load_ms = r.load_ms();
  out.server_ms = r.server_ms();
  out.round_trip_ms = rt_ms;
  return out;
}
}  // namespace

LoadReply Client::load_workspace(const WorkspaceUpload& up, double call_timeout_s) {
  auto t0 = Clock::now();
  Request req;
  req.kind(msg::RequestKind::KIND_LOAD_WORKSPACE);
  req.robot(up.robot);
  req.robot_yaml(up.robot_yaml);
  req.source(to_wire(up));
  Reply r = call(std::move(req), call_timeout_s > 0 ? call_timeout_s : opt_.request_timeout_s, upload_key(up));
  LoadReply out = to_load_reply(r, ms_since(t0));
  if (out.status == WireStatus::STATUS_OK) {
    std::lock_guard<std::mutex> lk(impl_->mu);
    impl_->ws_server[out.workspace_id] = out.server_id;
    if (opt_.keep_uploads) impl_->uploads[out.workspace_id] = up;
  }
  return out;
}

PlanReply Client::plan(const std::string& workspace_id, const std::vector<double>& start,
                       const std::vector<std::vector<double>>& goals, const PlanParams& params) {
  auto t0 = Clock::now();
  Request req;
  req.kind(msg::RequestKind::KIND_PLAN);
  req.workspace_id(workspace_id);
  req.start().v(start);
  for (const auto& g : goals) {
    msg::Vector v;
    v.v(g);
    req.goals().push_back(std::move(v));
  }
  req.planner(params.planner);
  req.timeout_s(params.timeout_s);
  req.smooth(params.smooth);
  req.seed(params.seed);
  // Without an explicit budget, leave room for every goal's planner budget (the server default is 5 s).
  double per_goal = params.timeout_s > 0 ? params.timeout_s : 5.0;
  double budget = params.call_timeout_s > 0 ? params.call_timeout_s
                                            : std::max(opt_.request_timeout_s, goals.size() * per_goal + 10.0);
  Reply r = call(req, budget, workspace_id);
  bool reloaded = false;
  if (r.status() == WireStatus::STATUS_UNKNOWN_WORKSPACE) {
    std::optional<WorkspaceUpload> up;
    {
      std::lock_guard<std::mutex> lk(impl_->mu);
      auto it = impl_->uploads.find(workspace_id);
      if (it != impl_->uploads.end()) up = it->second;
    }
    double left = budget - ms_since(t0) / 1000.0;
    if (up && left > 0) {
      LoadReply lr = load_workspace(*up, left);
      if (lr.status == WireStatus::STATUS_OK && lr.workspace_id == workspace_id) {
        reloaded = true;
        left = budget - ms_since(t0) / 1000.0;
        if (left > 0) r = call(req, left, workspace_id);
      }
    }
  }
  PlanReply out;
  out.status = r.status();
  out.message = r.message();
  out.server_id = r.server_id();
  out.cache_hit = r.cache_hit();
  out.reloaded = reloaded;
  out.server_ms = r.server_ms();
  out.round_trip_ms = ms_since(t0);
  for (const auto& pr : r.results()) {
    GoalResult g;
    g.status = pr.status();
    g.message = pr.message();
    g.planner = pr.planner();
    for (const auto& w : pr.trajectory()) g.trajectory.push_back(w.v());
    g.length = pr.length();
    g.verified = pr.verified();
    g.repaired = pr.repaired();
    for (const auto& t : pr.time_ms()) g.time_ms[t.name()] = t.ms();
    out.results.push_back(std::move(g));
  }
  return out;
}

std::future<PlanReply> Client::plan_async(const std::string& workspace_id, const std::vector<double>& start,
                                          const std::vector<std::vector<double>>& goals, const PlanParams& params) {
  return std::async(std::launch::async,
                    [this, workspace_id, start, goals, params] { return plan(workspace_id, start, goals, params); });
}

CMapReply Client::cmap(const std::string& workspace_id, double call_timeout_s) {
  Request req;
  req.kind(msg::RequestKind::KIND_CMAP);
  req.workspace_id(workspace_id);
  Reply r = call(req, call_timeout_s > 0 ? call_timeout_s : opt_.request_timeout_s, workspace_id);
  if (r.status() == WireStatus::STATUS_UNKNOWN_WORKSPACE) {
    std::optional<WorkspaceUpload> up;
    {
      std::lock_guard<std::mutex> lk(impl_->mu);
      auto it = impl_->uploads.find(workspace_id);
      if (it != impl_->uploads.end()) up = it->second;
    }
    if (up && load_workspace(*up, call_timeout_s).status == WireStatus::STATUS_OK) {
      r = call(req, call_timeout_s > 0 ? call_timeout_s : opt_.request_timeout_s, workspace_id);
    }
  }
  CMapReply out;
  out.status = r.status();
  out.message = r.message();
  out.shape.assign(r.cmap_shape().begin(), r.cmap_shape().end());
  out.cells = r.cmap_cells();
  out.min = r.cmap_min();
  out.max = r.cmap_max();
  return out;
}

LoadReply Client::drop_workspace(const std::string& workspace_id, double call_timeout_s) {
  auto t0 = Clock::now();
  Request req;
  req.kind(msg::RequestKind::KIND_DROP_WORKSPACE);
  req.workspace_id(workspace_id);
  Reply r = call(req, call_timeout_s > 0 ? call_timeout_s : opt_.request_timeout_s, workspace_id);
  std::lock_guard<std::mutex> lk(impl_->mu);
  impl_->uploads.erase(workspace_id);
  return to_load_reply(r, ms_since(t0));
}

}  // namespace c2g
