// A c2g peer of protocol version 2, built from the frozen IDL of that version (c2g_v2.idl) and the version-free hello
// type, and nothing of today's protocol library: the other side of the version tests (service_test.cpp,
// "ServiceVersions"). Loopback only, like every participant of the tests.
//   old_peer server DOMAIN SECONDS: announces itself as a protocol-2 server (hello and its v2 status) for SECONDS.
//   old_peer client DOMAIN SECONDS: what a protocol-2 client does to find a server: it sends a request on the v2
//     topic and reads the v2 status and the hello topic for SECONDS; it prints what it saw, one fact per line.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <functional>
#include <string>
#include <thread>

#include "c2g/hello/c2g_helloPubSubTypes.h"
#include "c2g/msg/c2g_v2PubSubTypes.h"

using namespace eprosima::fastdds::dds;

namespace {

// Unicast discovery on 127.0.0.1 and UDP on loopback only (no multicast), as the c2g participants of the tests.
DomainParticipant* loopback_participant(int domain) {
  DomainParticipantQos qos = PARTICIPANT_QOS_DEFAULT;
  qos.name("c2g-old-peer-v2");
  eprosima::fastrtps::rtps::Locator_t meta, self;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(meta, "127.0.0.1");
  eprosima::fastrtps::rtps::IPLocator::setIPv4(self, "127.0.0.1");
  meta.port = 0;
  auto& builtin = qos.wire_protocol().builtin;
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(meta);
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.initialPeersList.clear();
  builtin.initialPeersList.push_back(self);
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  udp->maxInitialPeersRange = 16;
  qos.transport().use_builtin_transports = false;
  qos.transport().user_transports.push_back(udp);
  return DomainParticipantFactory::get_instance()->create_participant(static_cast<DomainId_t>(domain), qos);
}

template <class Qos>
Qos announced(Qos q) {  // the status and hello endpoints' QoS: reliable, the last sample kept for late joiners
  q.reliability().kind = RELIABLE_RELIABILITY_QOS;
  q.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  q.history().kind = KEEP_LAST_HISTORY_QOS;
  q.history().depth = 1;
  return q;
}

template <class Sample>
int take_all(DataReader* r, const std::function<void(const Sample&)>& each) {
  int n = 0;
  Sample s;
  SampleInfo info;
  while (r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    each(s);
    ++n;
  }
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 || (std::string(argv[1]) != "server" && std::string(argv[1]) != "client")) {
    std::fprintf(stderr, "usage: old_peer server|client DOMAIN SECONDS\n");
    return 2;
  }
  const bool server = std::string(argv[1]) == "server";
  const int domain = std::atoi(argv[2]);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(std::atof(argv[3]));
  DomainParticipant* p = loopback_participant(domain);
  if (p == nullptr) {
    std::fprintf(stderr, "old_peer: no participant on domain %d\n", domain);
    return 1;
  }
  TypeSupport hello_type(new c2g::hello::HelloPubSubType()), status_type(new c2g::msg::ServerStatusPubSubType());
  TypeSupport request_type(new c2g::msg::RequestPubSubType()), reply_type(new c2g::msg::ReplyPubSubType());
  for (auto* t : {&hello_type, &status_type, &request_type, &reply_type}) t->register_type(p);
  // The names of protocol 2's topics (its protocol/include/c2g/protocol/dds.hpp); the hello topic has no version.
  Topic* hello = p->create_topic("c2g/hello", hello_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* status = p->create_topic("c2g/v2/status", status_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* request = p->create_topic("c2g/v2/request", request_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* reply = p->create_topic("c2g/v2/reply", reply_type.get_type_name(), TOPIC_QOS_DEFAULT);
  Publisher* pub = p->create_publisher(PUBLISHER_QOS_DEFAULT);
  Subscriber* sub = p->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  int rc = 0;
  if (server) {
    DataWriter* hw = pub->create_datawriter(hello, announced(DATAWRITER_QOS_DEFAULT));
    DataWriter* sw = pub->create_datawriter(status, announced(DATAWRITER_QOS_DEFAULT));
    c2g::hello::Hello h;
    h.server_id("v2-server");
    h.protocol(c2g::msg::PROTOCOL_VERSION);
    h.version("0.0.2-old");
    c2g::msg::ServerStatus st;
    st.server_id("v2-server");
    st.protocol(c2g::msg::PROTOCOL_VERSION);
    st.version("0.0.2-old");
    st.accepting(true);
    st.workers(1);
    st.robots({"planar2"});
    st.planners({"astar"});
    if (hw == nullptr || sw == nullptr || !hw->write(&h) || !sw->write(&st)) rc = 1;
    std::printf("announced v2-server (protocol %u)\n", c2g::msg::PROTOCOL_VERSION);
    std::fflush(stdout);
    while (rc == 0 && std::chrono::steady_clock::now() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  } else {
    DataReader* hr = sub->create_datareader(hello, announced(DATAREADER_QOS_DEFAULT));
    DataReader* sr = sub->create_datareader(status, announced(DATAREADER_QOS_DEFAULT));
    DataReaderQos rq = DATAREADER_QOS_DEFAULT;
    rq.reliability().kind = RELIABLE_RELIABILITY_QOS;
    DataReader* rr = sub->create_datareader(reply, rq);
    DataWriterQos wq = DATAWRITER_QOS_DEFAULT;
    wq.reliability().kind = RELIABLE_RELIABILITY_QOS;
    DataWriter* qw = pub->create_datawriter(request, wq);
    if (hr == nullptr || sr == nullptr || rr == nullptr || qw == nullptr) rc = 1;
    c2g::msg::Request req;
    req.client_id("old-client-v2");
    req.kind(c2g::msg::KIND_LOAD_WORKSPACE);
    req.robot("planar2");
    int statuses = 0, replies = 0, hellos = 0, sends = 0;
    std::string others;
    while (rc == 0 && std::chrono::steady_clock::now() < until) {
      if (sends < 20) {  // one request a quarter second for the first 5 s, as a client resends
        req.request_id(static_cast<unsigned long long>(++sends));
        qw->write(&req);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
      statuses += take_all<c2g::msg::ServerStatus>(sr, [](const c2g::msg::ServerStatus&) {});
      replies += take_all<c2g::msg::Reply>(rr, [](const c2g::msg::Reply&) {});
      hellos += take_all<c2g::hello::Hello>(hr, [&](const c2g::hello::Hello& h) {
        std::printf("hello %s protocol %u version %s\n", h.server_id().c_str(), h.protocol(), h.version().c_str());
        others += (others.empty() ? "" : ", ") + h.server_id() + " (protocol " + std::to_string(h.protocol()) + ")";
      });
    }
    std::printf("requests sent %d\nv2 status samples %d\nv2 replies %d\n", sends, statuses, replies);
    // What a protocol-2 client reports when it finds no server of its own version (its client.cpp).
    if (statuses == 0 && hellos > 0)
      std::printf("verdict: no server speaks protocol %u; found %s\n", c2g::msg::PROTOCOL_VERSION, others.c_str());
  }
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
  return rc;
}
