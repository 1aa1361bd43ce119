// The DDS adapter of the planning service: its entities and life cycle, and dispatch of each request to the worker
// pools (listener threads only take and queue; docs/design.md, "Threads"). Handling is the PlanningService's
// (request_mapping.cpp maps requests to it), replies go through the reply router, re-sent requests are answered
// from the reply cache, and the status publisher announces the server.
#include "c2g/server/server.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <mutex>
#include <thread>

#include "c2g/protocol/dds.hpp"
#include "c2g/protocol/wire.hpp"
#include "c2g/server/engine_protocol.hpp"
#include "c2g/server/planning_service.hpp"
#include "plan_chunks.hpp"
#include "reply_cache.hpp"
#include "reply_router.hpp"
#include "request_mapping.hpp"
#include "status_publisher.hpp"
#include "worker_pool.hpp"

namespace c2g::server {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::rtps::GuidPrefix_t;
using msg::Reply;
using msg::Request;
using msg::RequestKind;
using WS = msg::Status;

namespace {

// Goals per queued task of a multi-goal plan: small enough that another client's request waits at most a few
// goals' planning for a worker, large enough to keep the learned planner's batched goal heads (plan_chunks.hpp).
constexpr std::size_t kGoalsPerTask = 8;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string host_name() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  return host;
}

}  // namespace

// One listener object: the request readers' (on_data_available) and the participant's (discovery only).
struct Server::Impl : public fdds::DomainParticipantListener {
  ServerConfig cfg;
  std::string id;
  Clock::time_point started = Clock::now();
  PlanningService service;

  fdds::DomainParticipant* participant = nullptr;
  dds::Topics topics;
  fdds::Publisher* pub = nullptr;
  fdds::Subscriber* sub = nullptr;
  fdds::DataReader* req_reader = nullptr;  // default partition
  fdds::Subscriber* routed_sub = nullptr;
  fdds::DataReader* routed_reader = nullptr;  // partition c2g.server.<id>
  StatusPublisher status;                     // c2g/v<N>/status and c2g/hello
  ReplyRouter replies;                        // the one reply path: owns the reply writers
  ReplyCache<Reply> answered;                 // re-sent requests

  WorkerPool plan_pool, load_pool;
  std::atomic<bool> accepting{false};
  std::atomic<bool> stopped{false};

  std::atomic<uint64_t> n_requests{0}, n_ok{0}, n_error{0}, n_duplicates{0}, n_foreign{0}, n_busy{0};

  explicit Impl(ServerConfig c)
      : cfg(std::move(c)),
        id(cfg.id.empty() ? host_name() + "-" + std::to_string(::getpid()) : cfg.id),
        service(cfg, id),
        status(cfg.status_period_s, [this] { return make_status(); }),
        replies(cfg.match_wait_s),
        answered(cfg.reply_cache) {}

  // ---- DDS callbacks (Fast DDS threads: keep them short, create no entities) ----

  void on_subscriber_discovery(fdds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status != eprosima::fastrtps::rtps::ReaderDiscoveryInfo::DISCOVERED_READER) return;
    if (std::string(info.info.topicName().c_str()) != dds::kReplyTopic) return;
    for (const auto& name : info.info.m_qos.m_partition.names()) {
      std::string client;
      if (dds::client_of_partition(name, &client)) replies.want(client);
    }
  }

  void on_data_available(fdds::DataReader* r) override {
    fdds::SampleInfo info;
    while (true) {
      auto req = std::make_shared<Request>();
      if (r->take_next_sample(req.get(), &info) != ReturnCode_t::RETCODE_OK) break;
      if (!info.valid_data) continue;
      if (!req->server_id().empty() && req->server_id() != id) {  // routed to another server
        ++n_foreign;
        continue;
      }
      GuidPrefix_t prefix = eprosima::fastrtps::rtps::iHandle2GUID(info.publication_handle).guidPrefix;
      dispatch(std::move(req), prefix);
    }
  }

  // ---- requests ----

  void dispatch(std::shared_ptr<Request> req, GuidPrefix_t prefix) {
    const std::string key = ReplyCache<Reply>::key(req->client_id(), req->request_id());
    std::shared_ptr<const Reply> kept;
    switch (answered.begin(key, &kept)) {
      case ReplyCache<Reply>::Seen::kInProgress:
        ++n_duplicates;  // the answer is on its way
        return;
      case ReplyCache<Reply>::Seen::kAnswered:
        ++n_duplicates;
        replies.post(std::move(kept), prefix);
        return;
      case ReplyCache<Reply>::Seen::kNew:
        break;
    }
    ++n_requests;
    auto t0 = Clock::now();
    auto refuse = [this, req, prefix, key, t0] {
      Reply rep = make_reply(*req);
      rep.status(WS::STATUS_INTERNAL_ERROR);
      rep.message("server " + id + " is shutting down");
      finish(key, *req, std::move(rep), prefix, t0);
    };
    if (!accepting) return refuse();
    // Each client is a lane of the pools: served in turn, so one client's backlog cannot starve the others.
    const std::string& lane = req->client_id();
    const bool load = req->kind() == RequestKind::KIND_LOAD_WORKSPACE;
    WorkerPool& pool = load ? load_pool : plan_pool;
    WorkerPool::Push pushed;
    if (req->kind() == RequestKind::KIND_PLAN) {
      PlanOutcome refused;
      auto batch = service.prepare_plan(query_of(*req), &refused);
      auto answer = [this, req, prefix, key, t0](const PlanOutcome& o) {
        Reply rep = make_reply(*req);
        fill_plan(o, &rep);
        finish(key, *req, std::move(rep), prefix, t0);
      };
      if (batch) {
        pushed = queue_plan(plan_pool, service, lane, std::move(batch), kGoalsPerTask, answer);
      } else {  // a bad request or an unknown workspace: answered by a worker, without planning
        pushed = plan_pool.push_bounded({[answer, refused] { answer(refused); }, refuse}, lane);
      }
    } else {
      pushed = pool.push_bounded({[this, req, prefix, key, t0] {
                                    Reply rep = make_reply(*req);
                                    try {
                                      handle(service, *req, &rep);
                                    } catch (const std::exception& e) {
                                      rep.status(WS::STATUS_INTERNAL_ERROR);
                                      rep.message(std::string("internal error: ") + e.what());
                                    }
                                    finish(key, *req, std::move(rep), prefix, t0);
                                  },
                                  refuse},
                                 lane);
    }
    if (pushed == WorkerPool::Push::kFull) {
      // Answered at once (posted to the reply router); not kept, so a resend gets a new chance.
      ++n_busy;
      Reply rep = make_reply(*req);
      rep.status(WS::STATUS_BUSY);
      rep.message("server " + id + " is busy: " + std::to_string(pool.capacity()) + (load ? " loads" : " requests") +
                  " queued (" + (load ? "max_queued_loads" : "max_queued_plans") + "); retry later");
      finish(key, *req, std::move(rep), prefix, t0);
    }
  }

  Reply make_reply(const Request& req) const { return reply_to(req, id); }

  void finish(const std::string& key, const Request& req, Reply rep, GuidPrefix_t prefix, Clock::time_point t0) {
    rep.server_ms(ms_since(t0));
    (rep.status() == WS::STATUS_OK ? n_ok : n_error)++;
    if (rep.status() == WS::STATUS_BUSY) {  // one line per refusal would make a flood fill the log
      spdlog::debug("{} {}#{}: busy", kind_name(req.kind()), req.client_id(), req.request_id());
    } else if (rep.status() != WS::STATUS_OK) {
      spdlog::info("{} {}#{}: {}: {}", kind_name(req.kind()), req.client_id(), req.request_id(),
                   to_string(wire::from_wire(rep.status())), rep.message());
    } else {
      spdlog::debug("{} {}#{}: ok in {:.2f} ms", kind_name(req.kind()), req.client_id(), req.request_id(),
                    rep.server_ms());
    }
    auto shared = std::make_shared<const Reply>(std::move(rep));
    // C-map replies are big and cheap to recompute, busy ones must not stick: neither is kept.
    answered.finish(key, shared, req.kind() != RequestKind::KIND_CMAP && shared->status() != WS::STATUS_BUSY);
    replies.post(std::move(shared), prefix);
  }

  // ---- status topic ----

  msg::ServerStatus make_status() {
    ServerStatus st;
    st.server_id = id;
    st.protocol = dds::kProtocolVersion;
    st.version = C2G_VERSION_STRING;
    st.host = host_name();
    st.pid = static_cast<uint32_t>(::getpid());
    st.uptime_s = ms_since(started) / 1000.0;
    st.accepting = accepting.load();
    st.workers = static_cast<uint32_t>(plan_pool.threads() + load_pool.threads());
    st.requests = n_requests;
    st.replies_ok = n_ok;
    st.replies_error = n_error;
    st.duplicates = n_duplicates;
    st.foreign = n_foreign;
    fill_status(service, &st);
    return wire::to_wire(st);
  }

  // ---- life cycle ----

  bool start(std::string* error) {
    dds::ParticipantOptions po = cfg.dds;
    if (po.name == "c2g") po.name = "c2g-server-" + id;
    participant = dds::create_participant(po, error, this);
    if (!participant) return false;
    topics = dds::create_topics(participant);
    pub = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    sub = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (!topics.ok() || !pub || !sub) {
      *error = "cannot create DDS topics";
      return false;
    }
    int n = cfg.workers > 0 ? cfg.workers : std::max(2, static_cast<int>(std::thread::hardware_concurrency()));
    plan_pool.start(n, cfg.max_queued_plans);
    load_pool.start(cfg.load_workers, cfg.max_queued_loads);
    if (!replies.start(participant, topics.reply, error)) return false;
    // Requests routed to another server are dropped in on_data_available(); no content filter (Fast DDS 2.9 lost
    // fragmented samples with writer-side filtering: docs/service.md).
    accepting = true;
    // Two request readers: our partition (requests routed here by c2g clients) and the default partition
    // (requests for any server, and clients that route by the server_id field only).
    fdds::SubscriberQos sq = fdds::SUBSCRIBER_QOS_DEFAULT;
    sq.partition().push_back(dds::server_partition(id).c_str());
    routed_sub = participant->create_subscriber(sq);
    if (routed_sub) routed_reader = routed_sub->create_datareader(topics.request, dds::rpc_reader_qos(), this);
    req_reader = sub->create_datareader(topics.request, dds::rpc_reader_qos(), this);
    if (!req_reader || !routed_reader) {
      *error = "cannot create DDS readers";
      return false;
    }
    if (!status.start(pub, topics, id, error)) return false;
    spdlog::info("c2g server {} on DDS domain {}: {} planning + {} load workers, cache {} MB, robots [{}]", id,
                 dds::resolve_domain(cfg.dds.domain), n, cfg.load_workers, cfg.cache_bytes >> 20, service.robot_list());
    return true;
  }

  // Stops taking requests, answers the queued ones "shutting down", stops multi-goal requests between goals,
  // announces the shutdown, deletes the DDS entities.
  void stop() {
    if (stopped.exchange(true)) return;
    accepting = false;
    service.shutdown();
    if (req_reader) req_reader->set_listener(nullptr);  // no new requests
    if (routed_reader) routed_reader->set_listener(nullptr);
    load_pool.stop();
    plan_pool.stop();
    status.stop();  // the goodbye (accepting = false): clients stop routing here
    // The pools have answered everything queued; what waits for a reader gets half a second more.
    replies.stop(0.5);
    dds::delete_participant(participant);  // the router (its writers' listeners) outlives it
    participant = nullptr;
    spdlog::info("c2g server {} stopped ({} requests, {} ok, {} errors, {} of them busy)", id, n_requests.load(),
                 n_ok.load(), n_error.load(), n_busy.load());
  }
};

Server::Server(ServerConfig cfg) : impl_(std::make_unique<Impl>(std::move(cfg))) {}
Server::~Server() { stop(); }
bool Server::start(std::string* error) { return impl_->start(error); }
void Server::stop() { impl_->stop(); }
const std::string& Server::id() const { return impl_->id; }

}  // namespace c2g::server
