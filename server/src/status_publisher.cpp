#include "status_publisher.hpp"

#include "c2g/hello/c2g_hello.h"

namespace c2g::server {

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

StatusPublisher::StatusPublisher(double period_s, std::function<msg::ServerStatus()> snapshot)
    : period_s_(period_s), snapshot_(std::move(snapshot)) {}

StatusPublisher::~StatusPublisher() {
  if (thread_.joinable()) stop();
}

bool StatusPublisher::start(fdds::Publisher* pub, const dds::Topics& topics, const std::string& server_id,
                            std::string* error) {
  server_id_ = server_id;
  status_ = pub->create_datawriter(topics.status, dds::status_writer_qos());
  hello_ = pub->create_datawriter(topics.hello, dds::status_writer_qos());
  if (!status_ || !hello_) {
    *error = "cannot create the status writers";
    return false;
  }
  hello::Hello hi;
  hi.server_id(server_id);
  hi.protocol(dds::kProtocolVersion);
  hi.version(C2G_VERSION_STRING);
  hello_->write(&hi);  // transient local: every later reader gets it
  thread_ = std::thread([this] { run(); });
  return true;
}

void StatusPublisher::run() {
  std::unique_lock<std::mutex> lk(mu_);
  while (!stopping_) {
    lk.unlock();
    auto st = snapshot_();
    status_->write(&st);
    const auto next =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s_));
    lk.lock();
    cv_.wait_until(lk, next, [&] { return stopping_; });
  }
}

void StatusPublisher::stop() {
  {
    std::lock_guard<std::mutex> lk(mu_);
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  if (status_) {
    auto st = snapshot_();
    status_->write(&st);
    status_->dispose(&st, fdds::HANDLE_NIL);
    // Give reliable delivery of the goodbye a moment.
    status_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 300000000));
    status_ = nullptr;
  }
  if (hello_) {
    hello::Hello hi;
    hi.server_id(server_id_);
    hello_->dispose(&hi, fdds::HANDLE_NIL);
    hello_ = nullptr;
  }
}

}  // namespace c2g::server
