#include "echo_floor.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <iostream>
#include <map>
#include <random>
#include <thread>

#include "c2g/protocol/dds.hpp"

namespace c2g::tool {

namespace fdds = eprosima::fastdds::dds;

namespace {

constexpr const char* kEchoServerId = "echo";
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

// Waits on `ws` (a reader's data) until `deadline`, at most 0.2 s; false when nothing came.
bool wait_data(fdds::WaitSet& ws, std::chrono::steady_clock::time_point deadline) {
  fdds::ConditionSeq active;
  const auto left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
  if (left <= 0) return false;
  const double step = std::min(left, 0.2);  // short waits, so that a stop signal is seen
  return ws.wait(active, eprosima::fastrtps::Duration_t(step)) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
}

}  // namespace

int run_echo_server(const dds::ParticipantOptions& opt, int waypoints) {
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  std::string why;
  auto* p = dds::create_participant(opt, &why);
  if (p == nullptr) {
    std::cerr << "echo-serve: " << why << "\n";
    return 1;
  }
  const dds::Topics topics = dds::create_topics(p);
  // Requests come in the server's own partition, as a c2g client routes them to the server it picked.
  fdds::SubscriberQos sq = fdds::SUBSCRIBER_QOS_DEFAULT;
  sq.partition().push_back(dds::server_partition(kEchoServerId).c_str());
  auto* sub = topics.ok() ? p->create_subscriber(sq) : nullptr;
  auto* reader = sub ? sub->create_datareader(topics.request, dds::rpc_reader_qos()) : nullptr;
  if (reader == nullptr) {
    std::cerr << "echo-serve: cannot create the request reader\n";
    dds::delete_participant(p);
    return 1;
  }
  fdds::WaitSet ws;
  reader->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  ws.attach_condition(reader->get_statuscondition());
  // One reply writer per client partition, as the service's reply router has (created on a client's first request).
  std::map<std::string, fdds::DataWriter*> writers;
  std::cerr << "echo-serve: ready\n";
  msg::Request req;
  fdds::SampleInfo info;
  while (!g_stop) {
    if (!wait_data(ws, std::chrono::steady_clock::now() + std::chrono::milliseconds(200))) continue;
    while (reader->take_next_sample(&req, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const bool known = writers.count(req.client_id()) > 0;
      fdds::DataWriter*& w = writers[req.client_id()];
      if (!known) {  // once per client (a failed writer stays null: that client gets no replies)
        fdds::PublisherQos pq = fdds::PUBLISHER_QOS_DEFAULT;
        pq.partition().push_back(dds::client_partition(req.client_id()).c_str());
        auto* pub = p->create_publisher(pq);
        w = pub ? pub->create_datawriter(topics.reply, dds::rpc_writer_qos()) : nullptr;
        // Wait for the asker's reply reader, as the service's router does before its first reply.
        for (int i = 0; w && i < 500; ++i) {
          fdds::PublicationMatchedStatus s;
          w->get_publication_matched_status(s);
          if (s.current_count > 0) break;
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
      }
      if (w == nullptr) continue;
      msg::Reply r;
      r.client_id(req.client_id());
      r.request_id(req.request_id());
      r.server_id(kEchoServerId);
      r.kind(req.kind());
      r.status(msg::Status::STATUS_OK);
      msg::PlanResult g;
      g.status(msg::Status::STATUS_OK);
      g.planner(req.planner());
      msg::Vector q;
      q.v(req.start().v());
      for (int i = 0; i < waypoints; ++i) g.trajectory().push_back(q);
      for (const char* name : {"cmap", "plan", "search", "smooth", "verify", "total"}) {
        msg::Timing t;
        t.name(name);
        t.ms(0.01);
        g.time_ms().push_back(t);
      }
      g.verified(true);
      r.results().push_back(std::move(g));
      w->write(&r);
    }
  }
  dds::delete_participant(p);
  return 0;
}

struct EchoClient::Impl {
  fdds::DomainParticipant* p = nullptr;
  fdds::DataWriter* writer = nullptr;
  fdds::DataReader* reader = nullptr;
  fdds::WaitSet ws;
  std::string client_id;
  unsigned long long next_id = 1;
};

EchoClient::EchoClient(const dds::ParticipantOptions& opt) : impl_(new Impl) {
  std::random_device rd;
  impl_->client_id = "echo-client-" + std::to_string(rd()) + "-" + std::to_string(rd());
  impl_->p = dds::create_participant(opt, &error_);
  if (impl_->p == nullptr) return;
  const dds::Topics topics = dds::create_topics(impl_->p);
  if (!topics.ok()) {
    error_ = "cannot create the topics";
    return;
  }
  fdds::PublisherQos pq = fdds::PUBLISHER_QOS_DEFAULT;
  pq.partition().push_back(dds::server_partition(kEchoServerId).c_str());
  auto* pub = impl_->p->create_publisher(pq);
  impl_->writer = pub ? pub->create_datawriter(topics.request, dds::rpc_writer_qos()) : nullptr;
  fdds::SubscriberQos sq = fdds::SUBSCRIBER_QOS_DEFAULT;
  sq.partition().push_back(dds::client_partition(impl_->client_id).c_str());
  auto* sub = impl_->p->create_subscriber(sq);
  impl_->reader = sub ? sub->create_datareader(topics.reply, dds::rpc_reader_qos()) : nullptr;
  if (!impl_->writer || !impl_->reader) {
    error_ = "cannot create the request writer or the reply reader";
    impl_->writer = nullptr;  // connect() and call() then fail with this message
    impl_->reader = nullptr;
    return;
  }
  impl_->reader->get_statuscondition().set_enabled_statuses(fdds::StatusMask::data_available());
  impl_->ws.attach_condition(impl_->reader->get_statuscondition());
}

EchoClient::~EchoClient() {
  if (impl_->p) dds::delete_participant(impl_->p);
}

bool EchoClient::connect(double timeout_s) {
  if (!impl_->writer || !impl_->reader) return false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    fdds::PublicationMatchedStatus s;
    impl_->writer->get_publication_matched_status(s);
    if (s.current_count > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  error_ = "no echo server matched within " + std::to_string(timeout_s) + " s";
  return false;
}

bool EchoClient::call(msg::Request req, double timeout_s) {
  if (!impl_->writer || !impl_->reader) return false;
  const unsigned long long id = impl_->next_id++;
  req.client_id(impl_->client_id);
  req.request_id(id);
  if (!impl_->writer->write(&req)) {
    error_ = "write failed";
    return false;
  }
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(timeout_s));
  msg::Reply r;
  fdds::SampleInfo info;
  for (;;) {
    while (impl_->reader->take_next_sample(&r, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      if (info.valid_data && r.request_id() == id) return true;
    if (!wait_data(impl_->ws, deadline) && std::chrono::steady_clock::now() >= deadline) {
      error_ = "no echo reply within " + std::to_string(timeout_s) + " s";
      return false;
    }
  }
}

}  // namespace c2g::tool
