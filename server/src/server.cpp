#include "c2g/server/server.hpp"

#include <fastdds/rtps/common/InstanceHandle.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <deque>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <future>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>
#include <unordered_map>

#include "c2g/client/sha256.hpp"
#include "c2g/common/status.hpp"
#include "c2g/learning/learned_model.hpp"
#include "c2g/msg/c2gPubSubTypes.h"
#include "c2g/planning/planning_scene.hpp"
#include "c2g/robot/robot_model.hpp"
#include "c2g/server/wire_status.hpp"
#include "c2g/server/workspace_cache.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g::server {

namespace fdds = eprosima::fastdds::dds;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using eprosima::fastrtps::rtps::GuidPrefix_t;
using msg::Reply;
using msg::Request;
using msg::RequestKind;
using WS = msg::Status;

namespace {

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string default_server_id() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  return std::string(host) + "-" + std::to_string(::getpid());
}

std::string prefix_key(const GuidPrefix_t& p) { return std::string(reinterpret_cast<const char*>(p.value), 12); }

// A fixed pool of threads taking jobs from one queue.
class Pool {
 public:
  void start(int n) {
    for (int i = 0; i < n; ++i) threads_.emplace_back([this] { loop(); });
  }
  void push(std::function<void()> job) {
    {
      std::lock_guard<std::mutex> lk(mu_);
      jobs_.push_back(std::move(job));
    }
    cv_.notify_one();
  }
  // Runs the queued jobs, then joins.
  void stop() {
    {
      std::lock_guard<std::mutex> lk(mu_);
      stopping_ = true;
    }
    cv_.notify_all();
    for (auto& t : threads_) t.join();
    threads_.clear();
  }
  std::size_t queued() {
    std::lock_guard<std::mutex> lk(mu_);
    return jobs_.size();
  }
  std::size_t threads() const { return threads_.size(); }

 private:
  void loop() {
    while (true) {
      std::function<void()> job;
      {
        std::unique_lock<std::mutex> lk(mu_);
        cv_.wait(lk, [&] { return stopping_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      job();
    }
  }
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> jobs_;
  std::vector<std::thread> threads_;
  bool stopping_ = false;
};

bool valid_robot_name(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  }
  return true;
}

void hash_double(Sha256& h, double v) { h.update(&v, sizeof v); }

Config to_config(const std::vector<double>& v) {
  Config q(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) q[static_cast<Eigen::Index>(i)] = v[i];
  return q;
}

}  // namespace

struct Server::Impl : public fdds::DataReaderListener, public fdds::DataWriterListener {
  ServerConfig cfg;
  std::string id;
  Clock::time_point started = Clock::now();
  WorkspaceCache cache;

  fdds::DomainParticipant* participant = nullptr;
  fdds::Topic* req_topic = nullptr;
  fdds::Topic* rep_topic = nullptr;
  fdds::Topic* status_topic = nullptr;
  fdds::Publisher* pub = nullptr;
  fdds::Subscriber* sub = nullptr;
  fdds::DataReader* req_reader = nullptr;  // default partition
  fdds::Subscriber* routed_sub = nullptr;
  fdds::DataReader* routed_reader = nullptr;  // partition c2g.server.<id>
  fdds::DataWriter* rep_writer = nullptr;
  fdds::DataWriter* status_writer = nullptr;

  Pool plan_pool, load_pool;
  std::atomic<bool> accepting{false};
  std::atomic<bool> stopped{false};
  std::thread status_thread;
  std::mutex status_mu;
  std::condition_variable status_cv;

  // Participants (GUID prefixes) whose reply readers matched our reply writer, with a count of readers.
  std::mutex match_mu;
  std::condition_variable match_cv;
  std::map<std::string, int> matched;

  // Requests seen recently, for idempotent answers to re-sent requests: null while in progress.
  std::mutex recent_mu;
  std::unordered_map<std::string, std::shared_ptr<Reply>> recent;
  std::deque<std::string> recent_order;
  std::set<std::string> in_progress;

  // Loads in flight, so concurrent uploads of one workspace load it once.
  std::mutex loading_mu;
  std::map<std::string, std::shared_future<std::shared_ptr<CachedWorkspace>>> loading;

  std::mutex robots_mu;
  std::map<std::string, std::string> robot_texts;
  std::map<std::string, std::shared_ptr<const LearnedModel>> models;  // null = none or failed

  std::atomic<uint64_t> n_requests{0}, n_ok{0}, n_error{0}, n_duplicates{0}, n_foreign{0};

  explicit Impl(ServerConfig c) : cfg(std::move(c)), cache(cfg.cache_bytes) {
    id = cfg.id.empty() ? default_server_id() : cfg.id;
  }

  // ---- DDS callbacks (Fast DDS threads: keep them short) ----

  // Only the reply writer has this listener. No `w == rep_writer` test: matching with already discovered readers
  // can happen inside create_datawriter(), before rep_writer is assigned.
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    auto guid = eprosima::fastrtps::rtps::iHandle2GUID(s.last_subscription_handle);
    std::string key = prefix_key(guid.guidPrefix);
    {
      std::lock_guard<std::mutex> lk(match_mu);
      if (s.current_count_change > 0) {
        ++matched[key];
      } else if (s.current_count_change < 0 && --matched[key] <= 0) {
        matched.erase(key);
      }
    }
    match_cv.notify_all();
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

  void dispatch(std::shared_ptr<Request> req, GuidPrefix_t prefix) {
    std::string key = req->client_id() + "#" + std::to_string(req->request_id());
    {
      std::lock_guard<std::mutex> lk(recent_mu);
      if (in_progress.count(key)) {
        ++n_duplicates;  // the answer is on its way
        return;
      }
      auto it = recent.find(key);
      if (it != recent.end()) {
        ++n_duplicates;
        auto rep = it->second;
        plan_pool.push([this, rep, prefix] { send(*rep, prefix); });
        return;
      }
      in_progress.insert(key);
    }
    ++n_requests;
    if (!accepting) {
      Reply rep = make_reply(*req);
      rep.status(WS::STATUS_INTERNAL_ERROR);
      rep.message("server " + id + " is shutting down");
      finish(key, *req, std::move(rep), prefix, Clock::now());
      return;
    }
    auto t0 = Clock::now();
    Pool& pool = req->kind() == RequestKind::KIND_LOAD_WORKSPACE ? load_pool : plan_pool;
    pool.push([this, req, prefix, key, t0] {
      Reply rep = make_reply(*req);
      try {
        handle(*req, &rep);
      } catch (const std::exception& e) {
        rep.status(WS::STATUS_INTERNAL_ERROR);
        rep.message(std::string("internal error: ") + e.what());
      }
      finish(key, *req, std::move(rep), prefix, t0);
    });
  }

  Reply make_reply(const Request& req) {
    Reply rep;
    rep.client_id(req.client_id());
    rep.request_id(req.request_id());
    rep.server_id(id);
    rep.kind(req.kind());
    rep.workspace_id(req.workspace_id());
    return rep;
  }

  void finish(const std::string& key, const Request& req, Reply rep, GuidPrefix_t prefix, Clock::time_point t0) {
    rep.server_ms(ms_since(t0));
    (rep.status() == WS::STATUS_OK ? n_ok : n_error)++;
    if (rep.status() != WS::STATUS_OK) {
      spdlog::info("{} {}#{}: {}: {}", kind_name(req.kind()), req.client_id(), req.request_id(),
                   wire_status_name(rep.status()), rep.message());
    } else {
      spdlog::debug("{} {}#{}: ok in {:.2f} ms", kind_name(req.kind()), req.client_id(), req.request_id(),
                    rep.server_ms());
    }
    auto shared = std::make_shared<Reply>(std::move(rep));
    {
      std::lock_guard<std::mutex> lk(recent_mu);
      in_progress.erase(key);
      // C-map replies are big and cheap to recompute: not kept.
      if (req.kind() != RequestKind::KIND_CMAP) {
        recent[key] = shared;
        recent_order.push_back(key);
        while (recent_order.size() > cfg.reply_cache) {
          recent.erase(recent_order.front());
          recent_order.pop_front();
        }
      }
    }
    send(*shared, prefix);
  }

  // Never before the asking participant's reply reader has matched: an early reply would be lost.
  void send(const Reply& rep, GuidPrefix_t prefix) {
    std::string key = prefix_key(prefix);
    {
      std::unique_lock<std::mutex> lk(match_mu);
      if (!match_cv.wait_for(lk, std::chrono::duration<double>(cfg.match_wait_s),
                             [&] { return matched.count(key) > 0 || stopped.load(); })) {
        spdlog::warn("reply {}#{} dropped: the client's reply reader did not match within {} s", rep.client_id(),
                     rep.request_id(), cfg.match_wait_s);
        return;
      }
    }
    if (!rep_writer->write(const_cast<Reply*>(&rep))) {
      spdlog::warn("reply {}#{}: write failed", rep.client_id(), rep.request_id());
    }
  }

  static const char* kind_name(RequestKind k) {
    switch (k) {
      case RequestKind::KIND_LOAD_WORKSPACE:
        return "load";
      case RequestKind::KIND_PLAN:
        return "plan";
      case RequestKind::KIND_CMAP:
        return "cmap";
      case RequestKind::KIND_DROP_WORKSPACE:
        return "drop";
    }
    return "?";
  }

  // ---- request handlers ----

  void handle(const Request& req, Reply* rep) {
    switch (req.kind()) {
      case RequestKind::KIND_LOAD_WORKSPACE:
        return handle_load(req, rep);
      case RequestKind::KIND_PLAN:
        return handle_plan(req, rep);
      case RequestKind::KIND_CMAP:
        return handle_cmap(req, rep);
      case RequestKind::KIND_DROP_WORKSPACE:
        rep->status(cache.erase(req.workspace_id()) ? WS::STATUS_OK : WS::STATUS_UNKNOWN_WORKSPACE);
        return;
    }
    rep->status(WS::STATUS_BAD_REQUEST);
    rep->message("unknown request kind");
  }

  // Robot file text by name; throws InputError.
  std::string robot_text(const std::string& name) {
    std::lock_guard<std::mutex> lk(robots_mu);
    auto it = robot_texts.find(name);
    if (it != robot_texts.end()) return it->second;
    if (!valid_robot_name(name)) throw InputError("bad robot name '" + name + "' (letters, digits, _ and - only)");
    fs::path p = fs::path(cfg.robots_dir) / (name + ".yaml");
    std::ifstream f(p);
    if (!f) throw InputError("unknown robot '" + name + "' (no " + p.string() + "; have: " + robot_list() + ")");
    std::stringstream ss;
    ss << f.rdbuf();
    robot_texts[name] = ss.str();
    return ss.str();
  }

  // A robot sent as text that equals one of our robot files is that robot (and gets its learned model).
  std::string own_robot_name(const std::string& text) {
    for (const auto& n : robot_names()) {
      try {
        if (robot_text(n) == text) return n;
      } catch (const InputError&) {
      }
    }
    return "inline";
  }

  std::string robot_list() {
    std::string out;
    for (const auto& n : robot_names()) out += (out.empty() ? "" : ", ") + n;
    return out;
  }

  std::vector<std::string> robot_names() {
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(cfg.robots_dir, ec)) {
      if (e.path().extension() == ".yaml") out.push_back(e.path().stem().string());
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  std::shared_ptr<const LearnedModel> model_for(const std::string& robot_name, const RobotModel& robot) {
    std::lock_guard<std::mutex> lk(robots_mu);
    auto it = models.find(robot_name);
    if (it != models.end()) return it->second;
    std::shared_ptr<const LearnedModel> m;
    fs::path dir = fs::path(cfg.models_dir) / robot_name;
    if (robot_name != "inline" && fs::is_directory(dir)) {
      try {
        m = LearnedModel::load(dir.string(), robot);
        spdlog::info("learned model for {}: {}", robot_name, m->description());
      } catch (const std::exception& e) {
        spdlog::warn("no learned model for {}: {}", robot_name, e.what());
      }
    }
    models[robot_name] = m;
    return m;
  }

  void handle_load(const Request& req, Reply* rep) {
    auto t0 = Clock::now();
    const auto& src = req.source();
    std::string robot_name = req.robot_yaml().empty() ? req.robot() : own_robot_name(req.robot_yaml());
    std::string text;
    std::vector<uint8_t> bytes;
    WorkspaceSpec spec;
    try {
      text = req.robot_yaml().empty() ? robot_text(req.robot()) : req.robot_yaml();
      if (!src.data().empty()) {
        bytes = src.data();
      } else if (!src.path().empty()) {
        if (!cfg.allow_paths) throw InputError("this server does not read paths (allow_paths: false): send bytes");
        bytes = read_file_bytes(src.path());
      } else {
        throw InputError("no workspace: give data bytes or a path");
      }
      spec.name = !src.name().empty() ? src.name() : src.path();
      spec.kind = src.kind().empty() ? guess_workspace_kind(spec.name) : src.kind();
      if (src.mpp() > 0) spec.image.mpp = src.mpp();
      if (src.threshold() > 0) spec.image.threshold = src.threshold();
      spec.image.extrude = src.extrude();
      spec.depth.fx = src.fx();
      spec.depth.fy = src.fy();
      spec.depth.cx = src.cx();
      spec.depth.cy = src.cy();
      spec.depth.cam_pos = Eigen::Vector3d(src.cam_pos()[0], src.cam_pos()[1], src.cam_pos()[2]);
      spec.depth.cam_rpy = Eigen::Vector3d(src.cam_rpy()[0], src.cam_rpy()[1], src.cam_rpy()[2]);
      if (src.depth_resolution() > 0) spec.depth.resolution = src.depth_resolution();
      if (src.max_range() > 0) spec.depth.max_range = src.max_range();
      spec.has_base = src.has_base();
      spec.base = Eigen::Vector3d(src.base()[0], src.base()[1], src.base()[2]);
    } catch (const InputError& e) {
      rep->status(WS::STATUS_BAD_REQUEST);
      rep->message(e.what());
      return;
    }
    // The id covers what determines the scene: robot text, resolved kind, parameters, bytes (not the name).
    Sha256 h;
    h.update("c2g-ws-v1");
    for (const std::string* s : {&text, &spec.kind}) {
      uint64_t n = s->size();
      h.update(&n, sizeof n);
      h.update(*s);
    }
    for (double v :
         {spec.image.mpp, double(spec.image.threshold), spec.image.extrude, spec.depth.fx, spec.depth.fy, spec.depth.cx,
          spec.depth.cy, spec.depth.resolution, spec.depth.max_range, double(spec.has_base)}) {
      hash_double(h, v);
    }
    for (int i = 0; i < 3; ++i) {
      hash_double(h, spec.depth.cam_pos[i]);
      hash_double(h, spec.depth.cam_rpy[i]);
      hash_double(h, spec.has_base ? spec.base[i] : 0.0);
    }
    h.update(bytes.data(), bytes.size());
    std::string ws_id = "ws-" + h.hex_digest().substr(0, 32);
    rep->workspace_id(ws_id);

    if (cache.get(ws_id)) {
      rep->cache_hit(true);
      rep->status(WS::STATUS_OK);
      rep->load_ms(ms_since(t0));
      return;
    }
    // One load per id at a time; later uploads of the same workspace wait for it.
    std::promise<std::shared_ptr<CachedWorkspace>> promise;
    std::shared_future<std::shared_ptr<CachedWorkspace>> fut;
    bool owner = false;
    {
      std::lock_guard<std::mutex> lk(loading_mu);
      auto it = loading.find(ws_id);
      if (it != loading.end()) {
        fut = it->second;
      } else {
        fut = promise.get_future().share();
        loading[ws_id] = fut;
        owner = true;
      }
    }
    if (!owner) {
      auto entry = fut.get();
      rep->status(entry ? WS::STATUS_OK : WS::STATUS_BAD_REQUEST);
      rep->cache_hit(entry != nullptr);
      if (!entry) rep->message("the same workspace failed to load in a concurrent request");
      rep->load_ms(ms_since(t0));
      return;
    }
    std::shared_ptr<CachedWorkspace> entry;
    try {
      std::shared_ptr<RobotModel> robot = parse_robot_yaml(text, robot_name);
      Workspace ws = load_workspace(bytes, *robot, spec);
      auto scene = std::make_shared<PlanningScene>(robot, std::move(ws));
      scene->cmap();  // the first plan should not pay for it
      if (auto m = model_for(robot_name, *robot)) scene->set_model(m);
      entry = std::make_shared<CachedWorkspace>();
      entry->id = ws_id;
      entry->robot = robot_name;
      entry->description = spec.kind + " " + spec.name;
      entry->scene = scene;
      entry->bytes = scene->memory_bytes();
      for (const auto& ev : cache.put(entry)) spdlog::info("cache: evicted {}", ev);
      rep->status(WS::STATUS_OK);
      spdlog::info("loaded {} ({}, robot {}, {} bytes in, {:.1f} MB cached) in {:.1f} ms", ws_id, entry->description,
                   robot_name, bytes.size(), entry->bytes / 1048576.0, ms_since(t0));
    } catch (const InputError& e) {
      rep->status(WS::STATUS_BAD_REQUEST);
      rep->message(e.what());
    } catch (const std::bad_alloc&) {
      rep->status(WS::STATUS_INTERNAL_ERROR);
      rep->message("out of memory while loading the workspace");
    } catch (const std::exception& e) {
      rep->status(WS::STATUS_INTERNAL_ERROR);
      rep->message(std::string("workspace load failed: ") + e.what());
    }
    promise.set_value(entry);
    {
      std::lock_guard<std::mutex> lk(loading_mu);
      loading.erase(ws_id);
    }
    rep->load_ms(ms_since(t0));
  }

  std::shared_ptr<CachedWorkspace> lookup(const Request& req, Reply* rep) {
    auto entry = cache.get(req.workspace_id());
    if (!entry) {
      rep->status(WS::STATUS_UNKNOWN_WORKSPACE);
      rep->message("workspace '" + req.workspace_id() + "' is not loaded on server " + id +
                   " (never loaded, evicted, or the server restarted): load it again");
      return nullptr;
    }
    rep->cache_hit(true);
    return entry;
  }

  void handle_plan(const Request& req, Reply* rep) {
    if (req.goals().empty()) {
      rep->status(WS::STATUS_BAD_REQUEST);
      rep->message("no goal given");
      return;
    }
    if (!std::isfinite(req.timeout_s()) || req.timeout_s() < 0) {
      rep->status(WS::STATUS_BAD_REQUEST);
      rep->message("timeout_s must be a finite number >= 0");
      return;
    }
    auto entry = lookup(req, rep);
    if (!entry) return;
    PlanRequest pr;
    pr.start = to_config(req.start().v());
    pr.planner = req.planner().empty() ? cfg.default_planner : req.planner();
    pr.options.timeout_s = req.timeout_s() > 0 ? std::min(req.timeout_s(), cfg.max_timeout_s) : cfg.default_timeout_s;
    pr.options.smooth = req.smooth();
    pr.options.seed = req.seed();
    std::size_t failed = 0;
    WS first_failure = WS::STATUS_OK;
    std::string first_message;
    for (const auto& g : req.goals()) {
      pr.goal = to_config(g.v());
      PlanResult res = entry->scene->plan(pr);
      msg::PlanResult out;
      out.status(to_wire(res.status));
      out.message(res.message);
      out.planner(res.planner.empty() ? pr.planner : res.planner);
      for (const auto& q : res.trajectory) {
        msg::Vector v;
        v.v(std::vector<double>(q.data(), q.data() + q.size()));
        out.trajectory().push_back(std::move(v));
      }
      out.length(res.length);
      out.verified(res.verified);
      out.repaired(res.repaired);
      for (const auto& [name, ms] : res.time_ms) {
        msg::Timing t;
        t.name(name);
        t.ms(ms);
        out.time_ms().push_back(std::move(t));
      }
      if (res.status != Status::kOk && failed++ == 0) {
        first_failure = out.status();
        first_message = res.message;
      }
      rep->results().push_back(std::move(out));
    }
    // Planning may have computed a learned encoding: keep the cache bound honest.
    for (const auto& ev : cache.resize(entry->id, entry->scene->memory_bytes())) spdlog::info("cache: evicted {}", ev);
    rep->status(first_failure);
    if (failed == 1 && req.goals().size() == 1) {
      rep->message(first_message);
    } else if (failed > 0) {
      rep->message(std::to_string(failed) + " of " + std::to_string(req.goals().size()) +
                   " goals failed; first: " + first_message);
    }
  }

  void handle_cmap(const Request& req, Reply* rep) {
    auto entry = lookup(req, rep);
    if (!entry) return;
    const CMap& cm = entry->scene->cmap();
    rep->cmap_shape(std::vector<int32_t>(cm.n.begin(), cm.n.end()));
    rep->cmap_cells(cm.cells);
    for (const auto& l : cm.limits) {
      rep->cmap_min().push_back(l.min);
      rep->cmap_max().push_back(l.max);
    }
    rep->status(WS::STATUS_OK);
  }

  // ---- status topic ----

  msg::ServerStatus make_status() {
    msg::ServerStatus st;
    st.server_id(id);
    st.version(C2G_VERSION_STRING);
    char host[256] = {0};
    ::gethostname(host, sizeof host - 1);
    st.host(host);
    st.pid(static_cast<uint32_t>(::getpid()));
    st.uptime_s(ms_since(started) / 1000.0);
    st.accepting(accepting.load());
    st.workers(static_cast<uint32_t>(plan_pool.threads() + load_pool.threads()));
    st.requests(n_requests);
    st.replies_ok(n_ok);
    st.replies_error(n_error);
    st.duplicates(n_duplicates);
    st.foreign(n_foreign);
    CacheStats cs = cache.stats();
    st.cache_hits(cs.hits);
    st.cache_misses(cs.misses);
    st.cache_evictions(cs.evictions);
    st.cache_bytes(cs.bytes);
    st.cache_capacity_bytes(cs.capacity);
    for (const auto& e : cs.entries) {
      msg::CacheEntry ce;
      ce.workspace_id(e.id);
      ce.robot(e.robot);
      ce.description(e.description);
      ce.bytes(e.bytes);
      ce.hits(e.hits);
      st.cache().push_back(std::move(ce));
    }
    st.robots(robot_names());
    st.planners(planner_names());
    return st;
  }

  void status_loop() {
    std::unique_lock<std::mutex> lk(status_mu);
    while (!stopped) {
      lk.unlock();
      auto st = make_status();
      status_writer->write(&st);
      lk.lock();
      status_cv.wait_for(lk, std::chrono::duration<double>(cfg.status_period_s), [&] { return stopped.load(); });
    }
  }

  bool start(std::string* error) {
    dds::ParticipantOptions po = cfg.dds;
    if (po.name == "c2g") po.name = "c2g-server-" + id;
    participant = dds::create_participant(po, error);
    if (!participant) return false;
    fdds::TypeSupport treq(new msg::RequestPubSubType());
    fdds::TypeSupport trep(new msg::ReplyPubSubType());
    fdds::TypeSupport tst(new msg::ServerStatusPubSubType());
    treq.register_type(participant);
    trep.register_type(participant);
    tst.register_type(participant);
    req_topic = participant->create_topic(dds::kRequestTopic, treq.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    rep_topic = participant->create_topic(dds::kReplyTopic, trep.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    status_topic = participant->create_topic(dds::kStatusTopic, tst.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    pub = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    sub = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
    if (!req_topic || !rep_topic || !status_topic || !pub || !sub) {
      *error = "cannot create DDS topics";
      return false;
    }
    int n = cfg.workers > 0 ? cfg.workers : std::max(2, static_cast<int>(std::thread::hardware_concurrency()));
    plan_pool.start(n);
    load_pool.start(cfg.load_workers);
    status_writer = pub->create_datawriter(status_topic, dds::status_writer_qos());
    rep_writer = pub->create_datawriter(rep_topic, dds::rpc_writer_qos(), this);
    // Requests routed to another server are dropped in on_data_available(); no content filter (see the reply
    // reader in client.cpp: Fast DDS 2.9 lost fragmented samples with writer-side filtering).
    fdds::TopicDescription* req_desc = req_topic;
    accepting = true;
    // Two request readers: our partition (requests routed here by c2g clients) and the default partition
    // (requests for any server, and clients that route by the server_id field only).
    fdds::SubscriberQos sq = fdds::SUBSCRIBER_QOS_DEFAULT;
    sq.partition().push_back(dds::server_partition(id).c_str());
    routed_sub = participant->create_subscriber(sq);
    if (routed_sub) routed_reader = routed_sub->create_datareader(req_desc, dds::rpc_reader_qos(), this);
    req_reader = sub->create_datareader(req_desc, dds::rpc_reader_qos(), this);
    if (!status_writer || !rep_writer || !req_reader || !routed_reader) {
      *error = "cannot create DDS readers/writers";
      return false;
    }
    status_thread = std::thread([this] { status_loop(); });
    spdlog::info("c2g server {} on DDS domain {}: {} planning + {} load workers, cache {} MB, robots [{}]", id,
                 dds::resolve_domain(cfg.dds.domain), n, cfg.load_workers, cfg.cache_bytes >> 20, robot_list());
    return true;
  }

  void stop() {
    if (stopped.exchange(true)) return;
    accepting = false;
    if (req_reader) req_reader->set_listener(nullptr);  // no new requests
    if (routed_reader) routed_reader->set_listener(nullptr);
    match_cv.notify_all();
    { std::lock_guard<std::mutex> lk(status_mu); }
    status_cv.notify_all();
    if (status_thread.joinable()) status_thread.join();
    load_pool.stop();
    plan_pool.stop();
    if (status_writer) {
      auto st = make_status();  // accepting = false: clients stop routing here
      status_writer->write(&st);
      status_writer->dispose(&st, fdds::HANDLE_NIL);
      // Give reliable delivery of the goodbye a moment.
      status_writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 300000000));
    }
    if (rep_writer) rep_writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
    dds::delete_participant(participant);
    participant = nullptr;
    spdlog::info("c2g server {} stopped ({} requests, {} ok, {} errors)", id, n_requests.load(), n_ok.load(),
                 n_error.load());
  }
};

Server::Server(ServerConfig cfg) : impl_(std::make_unique<Impl>(std::move(cfg))) {}
Server::~Server() { stop(); }
bool Server::start(std::string* error) { return impl_->start(error); }
void Server::stop() { impl_->stop(); }
const std::string& Server::id() const { return impl_->id; }

namespace {
std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal = sig; }
}  // namespace

int run_server(const ServerConfig& cfg) {
  spdlog::set_level(spdlog::level::from_str(cfg.log_level));
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  Server server(cfg);
  std::string error;
  if (!server.start(&error)) {
    spdlog::error("cannot start the server: {}", error);
    return 1;
  }
  while (g_signal == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  spdlog::info("signal {}: shutting down", g_signal.load());
  server.stop();
  return 0;
}

}  // namespace c2g::server
