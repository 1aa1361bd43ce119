// A malformed request sample from any participant on the domain is dropped and the server keeps serving. The
// sample is fuzz/corpus/request/regress_bad_bool, the input fuzz/fuzz_request.cpp found: a CDR Request whose bool
// byte is neither 0 nor 1, on which fastddsgen's deserialize() throws out of Fast DDS's take() (the server
// terminated before protocol/include/c2g/protocol/type_support.hpp). It is written raw, under the IDL type name, by
// a participant of this process on the test domain (loopback).
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <thread>

#include "c2g/protocol/dds.hpp"
#include "raw_participant.hpp"
#include "service_test_util.hpp"

namespace c2g::test {
namespace {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::InstanceHandle_t;
using eprosima::fastrtps::rtps::SerializedPayload_t;

struct RawSample {
  std::vector<uint8_t> bytes;  // encapsulation header + CDR body, as on the wire
};

// Writes RawSample bytes as they are, registered under the Request type's name so that servers' readers match.
class RawRequestType : public fdds::TopicDataType {
 public:
  RawRequestType() {
    setName("c2g::msg::Request");
    m_typeSize = 1u << 16;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& b = static_cast<RawSample*>(data)->bytes;
    if (b.size() < 4 || b.size() > payload->max_size) return false;
    std::memcpy(payload->data, b.data(), b.size());
    payload->length = static_cast<uint32_t>(b.size());
    payload->encapsulation = b[1] == 1 ? CDR_LE : CDR_BE;
    return true;
  }
  bool deserialize(SerializedPayload_t*, void*) override { return false; }
  std::function<uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto n = static_cast<uint32_t>(static_cast<RawSample*>(data)->bytes.size());
    return [n] { return n; };
  }
  void* createData() override { return new RawSample(); }
  void deleteData(void* data) override { delete static_cast<RawSample*>(data); }
  bool getKey(void*, InstanceHandle_t*, bool) override { return false; }
};

WorkspaceUpload small_upload(int seed) {
  WorkspaceUpload up;
  up.robot = "planar2";
  up.kind = "image";
  up.name = "small.pgm";
  up.data = pgm_image(64, seed, 2, 8);
  up.mpp = 1.0 / 64;
  return up;
}

TEST(MalformedSample, DroppedAndTheServerKeepsServing) {
  ServerProcess server({"--status-period", "0.2"});
  server.start();
  ASSERT_TRUE(server.running());
  Client client(client_options());
  ASSERT_TRUE(client.connect(20.0)) << client.last_error() << "\nserver log:\n" << server.log();
  ASSERT_EQ(client.load_workspace(small_upload(1)).status, Status::kOk);

  std::string error;
  fdds::DomainParticipant* p = raw_participant("c2g-malformed", &error);
  ASSERT_NE(p, nullptr) << error;
  fdds::TypeSupport type(new RawRequestType());
  ASSERT_EQ(type.register_type(p), ReturnCode_t::RETCODE_OK);
  fdds::Topic* topic = p->create_topic(dds::kRequestTopic, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* pub = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  ASSERT_TRUE(topic && pub);
  fdds::DataWriter* writer = pub->create_datawriter(topic, dds::rpc_writer_qos());
  ASSERT_NE(writer, nullptr);
  ASSERT_GT(wait_for_match(writer, 20.0), 0) << "the raw writer never matched the server's request reader";

  RawSample bad;
  std::ifstream in(C2G_SOURCE_DIR "/fuzz/corpus/request/regress_bad_bool", std::ios::binary);
  bad.bytes.assign(std::istreambuf_iterator<char>(in), {});
  ASSERT_GT(bad.bytes.size(), 4u);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(writer->write(&bad));
  ASSERT_EQ(writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0)), ReturnCode_t::RETCODE_OK)
      << "the server never acknowledged the samples (died?)\nserver log:\n"
      << server.log();

  // Still running and answering: a new workspace (not a cached reply) loads and plans.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_TRUE(server.running()) << "server log:\n" << server.log();
  const auto ws = client.load_workspace(small_upload(2));
  EXPECT_EQ(ws.status, Status::kOk) << ws.message << "\nserver log:\n" << server.log();
  dds::delete_participant(p);
}

}  // namespace
}  // namespace c2g::test
