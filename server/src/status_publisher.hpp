#pragma once
// The server's announcements: its ServerStatus on c2g/v<N>/status every period (keyed by server id, transient
// local, so a new client sees every running server at once), and its protocol version on the version-free
// c2g/hello topic, read by clients of any version (docs/contract.md, "Protocol versions").
#include <condition_variable>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "c2g/msg/c2g.h"
#include "c2g/protocol/dds.hpp"

namespace c2g::server {

class StatusPublisher {
 public:
  // `snapshot` gives the status to publish (called on the publisher's thread, and once more at stop()).
  StatusPublisher(double period_s, std::function<msg::ServerStatus()> snapshot);
  ~StatusPublisher();
  // Creates both writers on `pub`, announces the version and starts publishing; false with *error on failure.
  bool start(eprosima::fastdds::dds::Publisher* pub, const dds::Topics& topics, const std::string& server_id,
             std::string* error);
  // Stops the thread, publishes the last status (the goodbye: clients stop routing here) and disposes both.
  void stop();

 private:
  void run();
  const double period_s_;
  std::function<msg::ServerStatus()> snapshot_;
  std::string server_id_;
  eprosima::fastdds::dds::DataWriter* status_ = nullptr;
  eprosima::fastdds::dds::DataWriter* hello_ = nullptr;
  std::thread thread_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stopping_ = false;
};

}  // namespace c2g::server
