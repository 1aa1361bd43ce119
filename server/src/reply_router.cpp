#include "reply_router.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <vector>

#include "c2g/protocol/dds.hpp"

namespace c2g::server {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {
// A client partition's writer that has matched nobody for this long is deleted (the client left).
constexpr double kIdleWriterS = 30.0;

std::string prefix_key(const ReplyRouter::Prefix& p) {
  return std::string(reinterpret_cast<const char*>(p.value), sizeof p.value);
}
}  // namespace

// A reply writer and the participants whose reply readers it has matched (by GUID prefix, with a count of readers).
struct ReplyRouter::Writer : public fdds::DataWriterListener {
  ReplyRouter* router = nullptr;
  fdds::Publisher* pub = nullptr;
  fdds::DataWriter* writer = nullptr;
  std::map<std::string, int> matched;           // guarded by router->mu_
  Clock::time_point idle_since = Clock::now();  // guarded by router->mu_: when `matched` became empty
  // No `w == writer` test: matching can happen inside create_datawriter(), before `writer` is assigned.
  void on_publication_matched(fdds::DataWriter*, const fdds::PublicationMatchedStatus& s) override {
    const std::string key = prefix_key(eprosima::fastrtps::rtps::iHandle2GUID(s.last_subscription_handle).guidPrefix);
    {
      std::lock_guard<std::mutex> lk(router->mu_);
      if (s.current_count_change > 0) {
        ++matched[key];
      } else if (s.current_count_change < 0 && --matched[key] <= 0) {
        matched.erase(key);
        if (matched.empty()) idle_since = Clock::now();
      }
      router->changed_ = true;
    }
    router->cv_.notify_all();
  }
};

ReplyRouter::ReplyRouter(double match_wait_s) : match_wait_s_(match_wait_s), default_(new Writer) {
  default_->router = this;
}

ReplyRouter::~ReplyRouter() {
  if (thread_.joinable()) stop(0);
}

bool ReplyRouter::start(fdds::DomainParticipant* participant, fdds::Topic* reply_topic, std::string* error) {
  participant_ = participant;
  topic_ = reply_topic;
  default_->pub = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  if (default_->pub) default_->writer = default_->pub->create_datawriter(topic_, dds::rpc_writer_qos(), default_.get());
  if (!default_->writer) {
    *error = "cannot create the reply writer";
    return false;
  }
  thread_ = std::thread([this] { run(); });
  return true;
}

void ReplyRouter::post(std::shared_ptr<const msg::Reply> reply, const Prefix& asker) {
  {
    std::lock_guard<std::mutex> lk(mu_);
    posted_.push_back({std::move(reply), prefix_key(asker),
                       Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(std::max(0.0, match_wait_s_)))});
  }
  cv_.notify_all();
}

void ReplyRouter::want(const std::string& client_id) {
  {
    std::lock_guard<std::mutex> lk(mu_);
    if (!wanted_.insert(client_id).second) return;
  }
  cv_.notify_all();
}

std::size_t ReplyRouter::pending() const {
  std::lock_guard<std::mutex> lk(mu_);
  return posted_.size() + waiting_;
}

void ReplyRouter::stop(double flush_s) {
  {
    std::lock_guard<std::mutex> lk(mu_);
    stopping_ = true;
    flush_until_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(flush_s));
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  // Reliable delivery of what was written: a moment for the acknowledgments.
  if (default_->writer) default_->writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  for (auto& [client, w] : clients_)
    if (w->writer) w->writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 200000000));
}

ReplyRouter::Writer* ReplyRouter::client_writer(const std::string& client_id) {
  if (!dds::valid_partition_id(client_id)) return nullptr;
  auto it = clients_.find(client_id);
  if (it != clients_.end()) return it->second.get();
  auto w = std::make_unique<Writer>();
  w->router = this;
  fdds::PublisherQos pq = fdds::PUBLISHER_QOS_DEFAULT;
  pq.partition().push_back(dds::client_partition(client_id).c_str());
  w->pub = participant_->create_publisher(pq);
  if (w->pub) w->writer = w->pub->create_datawriter(topic_, dds::rpc_writer_qos(), w.get());
  if (!w->writer) {
    spdlog::warn("cannot create the reply writer of client {}", client_id);
    if (w->pub) participant_->delete_publisher(w->pub);
    return nullptr;
  }
  return (clients_[client_id] = std::move(w)).get();
}

bool ReplyRouter::try_write(const Pending& p) {
  bool in_default;
  {
    std::lock_guard<std::mutex> lk(mu_);
    in_default = default_->matched.count(p.asker) > 0;
  }
  // The client's own partition unless its participant reads replies in the default partition.
  Writer* own = in_default ? nullptr : client_writer(p.reply->client_id());
  Writer* w = nullptr;
  {
    std::lock_guard<std::mutex> lk(mu_);
    if (own && own->matched.count(p.asker)) {
      w = own;
    } else if (default_->matched.count(p.asker)) {
      w = default_.get();
    } else if (own) {
      own->idle_since = Clock::now();  // a reply waits for it: not idle
    }
  }
  if (w == nullptr) return false;
  if (!w->writer->write(const_cast<msg::Reply*>(p.reply.get())))
    spdlog::warn("reply {}#{}: write failed", p.reply->client_id(), p.reply->request_id());
  return true;
}

void ReplyRouter::delete_idle_writers() {
  std::vector<std::unique_ptr<Writer>> idle;
  {
    std::lock_guard<std::mutex> lk(mu_);
    for (auto it = clients_.begin(); it != clients_.end();) {
      const Writer& w = *it->second;
      if (w.matched.empty() && std::chrono::duration<double>(Clock::now() - w.idle_since).count() > kIdleWriterS) {
        idle.push_back(std::move(it->second));
        it = clients_.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (auto& w : idle) {
    w->pub->delete_datawriter(w->writer);
    participant_->delete_publisher(w->pub);
  }
}

void ReplyRouter::run() {
  std::vector<Pending> held;  // waiting for their reader, in the order posted
  auto next_idle_check = Clock::now() + std::chrono::seconds(1);
  bool stopping = false;
  while (true) {
    std::deque<Pending> fresh;
    std::set<std::string> want;
    {
      std::unique_lock<std::mutex> lk(mu_);
      Clock::time_point wake = next_idle_check;
      for (const auto& p : held) wake = std::min(wake, p.give_up);
      if (stopping) wake = std::min(wake, flush_until_);
      cv_.wait_until(lk, wake,
                     [&] { return !posted_.empty() || !wanted_.empty() || changed_ || stopping_ != stopping; });
      fresh.swap(posted_);
      want.swap(wanted_);
      changed_ = false;
      stopping = stopping_;
    }
    for (const auto& c : want) client_writer(c);
    for (auto& p : fresh) held.push_back(std::move(p));
    const auto now = Clock::now();
    std::vector<Pending> still;
    for (auto& p : held) {
      if (try_write(p)) continue;
      if (now >= p.give_up || (stopping && now >= flush_until_)) {
        spdlog::warn("reply {}#{} dropped: the client's reply reader did not match within {} s", p.reply->client_id(),
                     p.reply->request_id(), stopping ? 0.0 : match_wait_s_);
        continue;
      }
      still.push_back(std::move(p));
    }
    held.swap(still);
    {
      std::lock_guard<std::mutex> lk(mu_);
      waiting_ = held.size();
      if (stopping && posted_.empty() && (held.empty() || now >= flush_until_)) return;
    }
    if (now >= next_idle_check) {
      delete_idle_writers();
      next_idle_check = now + std::chrono::seconds(1);
    }
  }
}

}  // namespace c2g::server
