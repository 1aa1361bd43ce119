#pragma once
// The server's one reply path. Any thread posts a reply here and returns at once; only the router's own thread
// creates reply writers and writes, as the server of the Fast DDS request/reply example owns its reply writer. A
// reply waits (up to match_wait_s) until the asking participant's reply reader has matched a writer, without
// holding back the replies of other clients: a client whose reader is slow to match delays only itself.
//
// Writers: one in the default partition (clients that use no partitions), and one per client partition
// (c2g.client.<client_id>, docs/service.md), made when the partition's reader is discovered (want()) or when the
// first reply for it is posted, and deleted when it has matched nobody for a while (the client left).
#include <condition_variable>
#include <deque>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/common/GuidPrefix_t.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "c2g/msg/c2g.h"

namespace c2g::server {

class ReplyRouter {
 public:
  using Prefix = eprosima::fastrtps::rtps::GuidPrefix_t;
  // Made before the participant, so that want() from the first discovery callbacks is kept; the router (its writers'
  // listeners) must outlive the participant.
  explicit ReplyRouter(double match_wait_s);
  ~ReplyRouter();
  ReplyRouter(const ReplyRouter&) = delete;
  ReplyRouter& operator=(const ReplyRouter&) = delete;

  // Creates the default partition's writer on `participant`'s `reply_topic` and starts the thread; false with
  // *error when the writer cannot be made. Both must outlive the thread (stop() before deleting the participant).
  bool start(eprosima::fastdds::dds::DomainParticipant* participant, eprosima::fastdds::dds::Topic* reply_topic,
             std::string* error);
  // Queues `reply` for the participant `asker` (the request's writer). Never blocks on DDS.
  void post(std::shared_ptr<const msg::Reply> reply, const Prefix& asker);
  // The reply reader of client partition `client_id` was discovered: make its writer ahead of the first reply.
  void want(const std::string& client_id);
  // Writes what can still be written within `flush_s`, drops the rest, stops the thread and waits (briefly) for the
  // writers' acknowledgments. The writers stay until the participant is deleted.
  void stop(double flush_s);

  std::size_t pending() const;  // replies waiting for their reader (tests, status)

 private:
  struct Writer;
  struct Pending {
    std::shared_ptr<const msg::Reply> reply;
    std::string asker;  // GUID prefix bytes
    std::chrono::steady_clock::time_point give_up;
  };
  void run();
  // The writer of `client_id`'s partition, created on first use (router thread only); nullptr when impossible.
  Writer* client_writer(const std::string& client_id);
  // Writes `p` when the asker's reader has matched (true: done, written or dropped as unwritable).
  bool try_write(const Pending& p);
  void delete_idle_writers();

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  const double match_wait_s_;
  std::unique_ptr<Writer> default_;
  std::map<std::string, std::unique_ptr<Writer>> clients_;  // by client id; router thread only
  std::thread thread_;

  mutable std::mutex mu_;  // guards the fields below and every Writer's `matched`; no DDS call is made holding it
  std::condition_variable cv_;
  std::deque<Pending> posted_;
  std::set<std::string> wanted_;
  bool changed_ = false;  // a match changed since the thread last looked
  bool stopping_ = false;
  std::chrono::steady_clock::time_point flush_until_;
  std::size_t waiting_ = 0;  // replies the thread holds for a reader
};

}  // namespace c2g::server
