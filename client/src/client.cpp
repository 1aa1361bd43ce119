// The client: DDS entities, request/reply correlation with resends, routing over the servers on the status topic.
// What goes on the wire is converted by the protocol library (c2g/protocol/wire.hpp).
#include "c2g/client/client.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <thread>

#include "c2g/hello/c2g_hello.h"
#include "c2g/protocol/dds.hpp"
#include "c2g/protocol/wire.hpp"

namespace c2g {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using msg::Reply;
using msg::Request;

namespace {

constexpr double kServerStaleS = 3.0;      // servers publish their status every second
constexpr double kResendBytesPerS = 20e6;  // a large request's first resend waits for its bytes to arrive

std::string random_id() {
  std::random_device rd;
  std::mt19937_64 rng((uint64_t(rd()) << 32) ^ rd() ^ uint64_t(::getpid()) ^
                      uint64_t(Clock::now().time_since_epoch().count()));
  std::ostringstream os;
  os << std::hex << rng() << rng();
  return os.str().substr(0, 24);
}

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

std::size_t request_bytes(const Request& req) {
  std::size_t n = req.source().data().size() + req.robot_yaml().size();
  for (const auto& f : req.robot_files()) n += f.name().size() + f.data().size();
  for (const auto& g : req.goals()) n += g.v().size() * sizeof(double);
  return n;
}

LoadReply to_load_reply(const Reply& r, double rt_ms) {
  LoadReply out;
  out.status = wire::from_wire(r.status());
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

struct Client::Impl {
  const ClientOptions* opt = nullptr;
  fdds::DomainParticipant* participant = nullptr;
  dds::Topics topics;
  fdds::Publisher* pub = nullptr;
  fdds::Subscriber* sub = nullptr;
  fdds::Subscriber* reply_sub = nullptr;  // partition c2g.client.<client_id>
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reply_reader = nullptr;
  fdds::DataReader* status_reader = nullptr;
  fdds::DataReader* hello_reader = nullptr;  // read when no server of our version is found: which versions are there

  struct WriterListener : public fdds::DataWriterListener {
    Impl* impl;
    void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
      std::lock_guard<std::mutex> lk(impl->mu);
      impl->writer_matched = s.current_count;
      impl->last_match_change = Clock::now();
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
  std::minstd_rand jitter{std::random_device{}()};  // busy-retry waits; guarded by mu
  int writer_matched = 0;
  int reader_matched = 0;
  Clock::time_point last_match_change = Clock::now();  // a match count changed, or a server came or went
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
      impl->last_match_change = Clock::now();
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
      if (info.valid_data && rep.client_id() != opt->client_id) ++foreign;
      if (info.valid_data && rep.client_id() == opt->client_id) {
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
        if (servers.count(st.server_id()) == 0) last_match_change = Clock::now();
        servers[st.server_id()] = ServerInfo{wire::from_wire(st), Clock::now()};
      } else {
        // Disposed, writer gone, or shutting down: stop routing to it.
        std::string id = info.valid_data ? st.server_id() : server_by_handle[info.instance_handle];
        if (servers.erase(id) > 0) last_match_change = Clock::now();
      }
      cv.notify_all();
    }
  }

  // Servers on the hello topic that speak another protocol version: "ID (protocol P, version V)", comma-separated.
  std::string other_versions() {
    std::string out;
    fdds::LoanableSequence<hello::Hello> data;
    fdds::SampleInfoSeq infos;
    // read, not take: the samples stay for the next look; KEEP_LAST 1 per server bounds them.
    if (!hello_reader || hello_reader->read(data, infos) != ReturnCode_t::RETCODE_OK) return out;
    for (fdds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
      const hello::Hello& h = data[i];
      if (!infos[i].valid_data || infos[i].instance_state != fdds::ALIVE_INSTANCE_STATE ||
          h.protocol() == dds::kProtocolVersion)
        continue;
      out += (out.empty() ? "" : ", ") + h.server_id() + " (protocol " + std::to_string(h.protocol()) + ", version " +
             h.version() + ")";
    }
    hello_reader->return_loan(data, infos);
    return out;
  }

  bool create_entities(std::string* error) {
    if (!dds::valid_partition_id(opt->client_id)) {
      *error = "client id '" + opt->client_id + "' must be non-empty and free of * ? [ ] (it names a DDS partition)";
      return false;
    }
    dds::ParticipantOptions po = opt->dds;
    if (po.name == "c2g") po.name = "c2g-client-" + opt->client_id;
    participant = dds::create_participant(po, error);
    if (!participant) return false;
    topics = dds::create_topics(participant);
    pub = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    sub = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    // Our own partition: only the servers' writers for this client match, so no other client's reply reaches us.
    // (No content filter: Fast DDS's SQL filter needs type objects, which other vendors reject, and Fast DDS 2.9's
    // writer-side filtering lost fragmented samples, eProsima/Fast-DDS issue #6017; partitions filter at matching.)
    fdds::SubscriberQos rq = fdds::SUBSCRIBER_QOS_DEFAULT;
    rq.partition().push_back(dds::client_partition(opt->client_id).c_str());
    reply_sub = participant->create_subscriber(rq);
    if (!topics.ok() || !pub || !sub || !reply_sub) {
      *error = "cannot create DDS topics";
      return false;
    }
    // Reply reader before the request writer: a server only answers once it has matched our reader.
    reply_reader = reply_sub->create_datareader(topics.reply, dds::rpc_reader_qos(), &reply_listener);
    status_reader = sub->create_datareader(topics.status, dds::status_reader_qos(), &status_listener);
    hello_reader = sub->create_datareader(topics.hello, dds::status_reader_qos());
    writer = pub->create_datawriter(topics.request, dds::rpc_writer_qos(), &writer_listener);
    if (!reply_reader || !status_reader || !hello_reader || !writer) {
      *error = "cannot create DDS readers/writers";
      return false;
    }
    return true;
  }

  // connect()'s second try: deletes the participant with everything in it (the listeners are members of this object
  // and outlive it), forgets what it had matched and makes a new one. Only before the first request.
  bool restart_entities(std::string* error) {
    dds::delete_participant(participant);
    participant = nullptr;
    topics = dds::Topics{};
    pub = nullptr;
    sub = reply_sub = nullptr;
    writer = nullptr;
    reply_reader = status_reader = hello_reader = nullptr;
    {
      std::lock_guard<std::mutex> lk(mu);
      writer_matched = reader_matched = 0;
      last_match_change = Clock::now();
      servers.clear();
      server_by_handle.clear();
      routed.clear();
    }
    return create_entities(error);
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
      if (raw->pub) raw->writer = raw->pub->create_datawriter(topics.request, dds::rpc_writer_qos(), raw);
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

  // The largest per-goal default budget and whole-request bound that live servers announce (0 where none has).
  void announced_timeouts(double* per_goal, double* whole) const {
    std::lock_guard<std::mutex> lk(mu);
    *per_goal = *whole = 0;
    for (const auto& id : live_servers_locked()) {
      const ServerStatus& st = servers.at(id).status;
      *per_goal = std::max(*per_goal, st.default_timeout_s);
      *whole = std::max(*whole, st.max_timeout_s);
    }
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

  // Sends `req` (its client_id, request_id and server_id filled in here) and waits for its reply, re-sending it
  // (first_resend_s, then doubling up to resend_interval_s); status timeout when none came within timeout_s.
  Reply call(Request& req, double timeout_s, const std::string& route_key) {
    Reply timeout_reply;
    timeout_reply.client_id(opt->client_id);
    timeout_reply.kind(req.kind());
    if (writer == nullptr) {
      timeout_reply.status(msg::Status::STATUS_INTERNAL_ERROR);
      timeout_reply.message("client is not connected (call connect() first)");
      return timeout_reply;
    }
    uint64_t rid;
    {
      std::lock_guard<std::mutex> lk(mu);
      rid = next_request++;
      pending.emplace(rid, std::nullopt);
    }
    req.client_id(opt->client_id);
    req.request_id(rid);
    timeout_reply.request_id(rid);
    const auto deadline = Clock::now() + seconds(timeout_s);
    double gap_s = opt->first_resend_s + static_cast<double>(request_bytes(req)) / kResendBytesPerS;
    int sends = 0;
    const auto busy_until = std::min(deadline, Clock::now() + seconds(opt->busy_retry_s));
    double busy_wait_s = 0.05;
    std::unique_lock<std::mutex> lk(mu);
    while (true) {
      req.server_id(opt->server_id.empty() ? route_locked(route_key) : opt->server_id);
      const auto until = std::min(deadline, Clock::now() + seconds(gap_s));
      fdds::DataWriter* w = writer_for_locked(req.server_id(), lk, until);
      lk.unlock();
      // write() copies the sample into the writer's history; it may block while the history is full.
      const bool wrote = w->write(&req);
      ++sends;
      lk.lock();
      if (cv.wait_until(lk, until, [&] { return pending[rid].has_value(); })) {
        Reply r = std::move(*pending[rid]);
        const auto wait = seconds(busy_wait_s * std::uniform_real_distribution<double>(0.5, 1.0)(jitter));
        if (r.status() == msg::Status::STATUS_BUSY && Clock::now() + wait < busy_until) {
          // The server keeps no busy reply: the same request id gets a fresh chance.
          cv.wait_for(lk, wait, [] { return false; });
          pending[rid].reset();  // also a busy reply to an earlier send that came meanwhile
          busy_wait_s = std::min(2 * busy_wait_s, 1.0);
          continue;
        }
        pending.erase(rid);
        return r;
      }
      if (Clock::now() >= deadline) {
        pending.erase(rid);
        std::ostringstream os;
        os << "no reply within " << timeout_s << " s (" << sends << " sends" << (wrote ? "" : ", last write failed")
           << ", servers known: " << live_servers_locked().size() << ")";
        timeout_reply.status(msg::Status::STATUS_TIMEOUT);
        timeout_reply.message(os.str());
        return timeout_reply;
      }
      gap_s = std::max(gap_s, std::min(2 * gap_s, opt->resend_interval_s));
    }
  }

  std::optional<WorkspaceUpload> kept_upload(const std::string& workspace_id) {
    std::lock_guard<std::mutex> lk(mu);
    auto it = uploads.find(workspace_id);
    if (it == uploads.end()) return std::nullopt;
    return it->second;
  }

  ~Impl() {
    if (participant) dds::delete_participant(participant);  // before `routed`: its listeners must outlive writers
  }
};

Client::Client(ClientOptions opt) : opt_(std::move(opt)), impl_(std::make_unique<Impl>()) {
  if (opt_.client_id.empty()) opt_.client_id = random_id();
  impl_->opt = &opt_;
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
  if (im.participant == nullptr && !im.create_entities(&error_)) return false;
  std::unique_lock<std::mutex> lk(im.mu);
  auto ready = [&] {
    if (im.writer_matched == 0 || im.reader_matched == 0) return false;
    auto live = im.live_servers_locked();
    if (opt_.server_id.empty()) return !live.empty();
    return std::find(live.begin(), live.end(), opt_.server_id) != live.end();
  };
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  // Under loss a participant sometimes stays half matched: some of a server's endpoints matched and the rest never
  // do (seen with DDS Security at 10% loss: the request reader matched, no reply writer within 30 s; Fast DDS 2.9
  // does not repeat that endpoint's secure handshake). The participant's own secure handshake can stall the same way,
  // with nothing matched at all (seen: 1 of 10 fresh secured calls at 10% loss, nothing in 30 s, where the others took
  // a median of 9 s). When a half match has not changed for kStallS, or nothing matched for kSilentS, and nothing was
  // sent yet, the rest of the wait goes on with a new participant, once.
  constexpr double kStallS = 8.0, kSilentS = 14.0;
  bool found = false;
  std::string restarted;  // why a new participant was tried
  while (!(found = ready()) && Clock::now() < deadline) {
    const bool half_matched = im.writer_matched > 0 || im.reader_matched > 0 || !im.live_servers_locked().empty();
    const bool may_restart = restarted.empty() && im.next_request == 1;
    const auto due = im.last_match_change + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(half_matched ? kStallS : kSilentS));
    if (may_restart && Clock::now() >= due) {
      lk.unlock();
      if (!im.restart_entities(&error_)) return false;
      std::ostringstream why;
      why << (half_matched ? "a half match stalled for " : "nothing matched for ")
          << (half_matched ? kStallS : kSilentS) << " s";
      restarted = why.str();
      lk.lock();
      continue;
    }
    // Wake when something changes (the listeners notify), when a stall could be due, or at the deadline.
    im.cv.wait_until(lk, may_restart ? std::min(deadline, due) : deadline);
  }
  if (!found) {
    std::ostringstream os;
    os << "no c2g server on DDS domain " << dds::resolve_domain(opt_.dds.domain) << " within " << timeout_s
       << " s (request readers matched: " << im.writer_matched << ", reply writers matched: " << im.reader_matched
       << ", servers announced: " << im.live_servers_locked().size()
       << (restarted.empty() ? "" : "; a new participant was tried after " + restarted) << ")";
    lk.unlock();
    const std::string others = im.other_versions();
    if (!others.empty())
      os << "; found servers of another protocol version: " << others << ", while this client speaks protocol "
         << dds::kProtocolVersion
         << " (docs/contract.md, \"Protocol versions\"): use a client and server of one version";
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

LoadReply Client::load_workspace(const WorkspaceUpload& up, double call_timeout_s) {
  auto t0 = Clock::now();
  Request req;
  req.kind(msg::RequestKind::KIND_LOAD_WORKSPACE);
  wire::put_upload(up, &req);
  Reply r = impl_->call(req, call_timeout_s > 0 ? call_timeout_s : opt_.request_timeout_s, upload_key(up));
  LoadReply out = to_load_reply(r, ms_since(t0));
  if (out.status == Status::kOk) {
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
  req.start(wire::to_wire(start));
  for (const auto& g : goals) req.goals().push_back(wire::to_wire(g));
  req.planner(params.planner);
  req.timeout_s(params.timeout_s);
  req.smooth(params.smooth);
  req.seed(params.seed);
  req.timing(wire::to_wire(params.timing));
  for (const auto& [name, v] : params.settings) {
    msg::Setting s;
    s.name(name);
    s.value(v);
    req.settings().push_back(std::move(s));
  }
  // Without an explicit budget, leave room for every goal's planner budget: the servers announce their default and
  // the bound of a whole request from its arrival (5 s and no bound where none has announced them yet).
  double announced_default, announced_max;  // read in place: a copy of the servers' status costs dozens of strings
  impl_->announced_timeouts(&announced_default, &announced_max);
  const double per_goal = params.timeout_s > 0 ? params.timeout_s : announced_default > 0 ? announced_default : 5.0;
  double wanted = goals.size() * per_goal + 10.0;
  if (announced_max > 0) wanted = std::min(wanted, announced_max + 10.0);
  const double budget = params.call_timeout_s > 0 ? params.call_timeout_s : std::max(opt_.request_timeout_s, wanted);
  Reply r = impl_->call(req, budget, workspace_id);
  bool reloaded = false;
  if (r.status() == msg::Status::STATUS_UNKNOWN_WORKSPACE) {
    auto up = impl_->kept_upload(workspace_id);
    double left = budget - ms_since(t0) / 1000.0;
    if (up && left > 0) {
      LoadReply lr = load_workspace(*up, left);
      if (lr.status == Status::kOk && lr.workspace_id == workspace_id) {
        reloaded = true;
        left = budget - ms_since(t0) / 1000.0;
        if (left > 0) r = impl_->call(req, left, workspace_id);
      }
    }
  }
  PlanReply out;
  out.status = wire::from_wire(r.status());
  out.message = r.message();
  out.server_id = r.server_id();
  out.cache_hit = r.cache_hit();
  out.reloaded = reloaded;
  out.server_ms = r.server_ms();
  out.round_trip_ms = ms_since(t0);
  for (const auto& pr : r.results()) out.results.push_back(wire::from_wire(pr));
  return out;
}

std::future<PlanReply> Client::plan_async(const std::string& workspace_id, const std::vector<double>& start,
                                          const std::vector<std::vector<double>>& goals, const PlanParams& params) {
  return std::async(std::launch::async,
                    [this, workspace_id, start, goals, params] { return plan(workspace_id, start, goals, params); });
}

CMapReply Client::cmap(const std::string& workspace_id, double call_timeout_s) {
  const double budget = call_timeout_s > 0 ? call_timeout_s : opt_.request_timeout_s;
  Request req;
  req.kind(msg::RequestKind::KIND_CMAP);
  req.workspace_id(workspace_id);
  Reply r = impl_->call(req, budget, workspace_id);
  if (r.status() == msg::Status::STATUS_UNKNOWN_WORKSPACE) {
    auto up = impl_->kept_upload(workspace_id);
    if (up && load_workspace(*up, call_timeout_s).status == Status::kOk) r = impl_->call(req, budget, workspace_id);
  }
  CMapReply out;
  out.status = wire::from_wire(r.status());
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
  Reply r = impl_->call(req, call_timeout_s > 0 ? call_timeout_s : opt_.request_timeout_s, workspace_id);
  std::lock_guard<std::mutex> lk(impl_->mu);
  impl_->uploads.erase(workspace_id);
  return to_load_reply(r, ms_since(t0));
}

}  // namespace c2g
