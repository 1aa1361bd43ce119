// One reply path that no client can hold up (server/src/reply_router.cpp): a client whose reply reader matches
// late gets its reply once it matches, and meanwhile another client is served, on a server with one planning
// worker. Before the router, the worker that finished the late client's request waited for its reader (up to
// match_wait_s) before taking the next request: the other client's plans queued behind it, and the late client's
// reply was dropped before its reader came. Asserted by counts and order, not by wall-clock times.
#include <gtest/gtest.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fstream>
#include <thread>

#include "c2g/msg/c2g.h"
#include "c2g/protocol/dds.hpp"
#include "c2g/protocol/wire.hpp"
#include "raw_participant.hpp"
#include "service_test_util.hpp"

namespace c2g::test {
namespace {

namespace fdds = eprosima::fastdds::dds;

TEST(SlowReader, ALateReaderGetsItsReplyAndDelaysNoOneElse) {
  // A long match wait, so that the late client's reply is still held when its reader comes.
  const std::string config = "/tmp/c2g-slow-reader-" + std::to_string(::getpid()) + ".yaml";
  std::ofstream(config) << "server:\n  workers: 1\n  match_wait_s: 60\n";
  ServerProcess server({"--config", config, "--status-period", "0.2"});
  server.start();
  ASSERT_TRUE(server.running());
  Client fast(client_options());
  ASSERT_TRUE(fast.connect(20.0)) << fast.last_error() << "\nserver log:\n" << server.log();
  WorkspaceUpload up;
  up.robot = "planar2";
  up.kind = "image";
  up.name = "slow.pgm";
  up.data = pgm_image(64, 3, 2, 8);
  up.mpp = 1.0 / 64;
  const auto ws = fast.load_workspace(up);
  ASSERT_EQ(ws.status, Status::kOk) << ws.message;

  // The late client: a participant that sends a plan request and has no reply reader yet.
  std::string error;
  fdds::DomainParticipant* p = raw_participant("c2g-late-client", &error);
  ASSERT_NE(p, nullptr) << error;
  const dds::Topics topics = dds::create_topics(p);
  ASSERT_TRUE(topics.ok());
  fdds::Publisher* pub = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::DataWriter* writer = pub->create_datawriter(topics.request, dds::rpc_writer_qos());
  ASSERT_NE(writer, nullptr);
  ASSERT_GT(wait_for_match(writer, 20.0), 0) << "the late client never matched the server's request reader";
  msg::Request req;
  req.client_id("late-1");
  req.request_id(7);
  req.kind(msg::RequestKind::KIND_PLAN);
  req.workspace_id(ws.workspace_id);
  req.start(wire::to_wire(std::vector<double>{1.57, 0}));
  req.goals().push_back(wire::to_wire(std::vector<double>{-1.57, 0.5}));
  req.planner("astar");
  req.smooth(true);
  req.seed(1);
  ASSERT_TRUE(writer->write(&req));
  ASSERT_EQ(writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0)), ReturnCode_t::RETCODE_OK);

  // The other client is served meanwhile, by the one worker, while the late reply is held.
  PlanParams params;
  params.planner = "astar";
  params.call_timeout_s = 30;
  int served = 0;
  for (int i = 0; i < 5; ++i) {
    const auto r = fast.plan(ws.workspace_id, {1.57, 0}, {{-1.57, 0.2 * i}}, params);
    served += r.status == Status::kOk;
  }
  EXPECT_EQ(served, 5) << server.log();

  // Now the late reader: the reply that was held for it arrives.
  fdds::SubscriberQos sq = fdds::SUBSCRIBER_QOS_DEFAULT;
  sq.partition().push_back(dds::client_partition("late-1").c_str());
  fdds::Subscriber* sub = p->create_subscriber(sq);
  fdds::DataReader* reader = sub->create_datareader(topics.reply, dds::rpc_reader_qos());
  ASSERT_NE(reader, nullptr);
  int got = 0;
  msg::Status status = msg::Status::STATUS_INTERNAL_ERROR;
  const auto reply_until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (got == 0 && std::chrono::steady_clock::now() < reply_until) {
    msg::Reply rep;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&rep, &info) == ReturnCode_t::RETCODE_OK)
      if (info.valid_data && rep.client_id() == "late-1" && rep.request_id() == 7) {
        ++got;
        status = rep.status();
      }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_EQ(got, 1) << "the late client's reply was lost\nserver log:\n" << server.log();
  EXPECT_EQ(status, msg::Status::STATUS_OK);
  dds::delete_participant(p);
  std::remove(config.c_str());
}

}  // namespace
}  // namespace c2g::test
