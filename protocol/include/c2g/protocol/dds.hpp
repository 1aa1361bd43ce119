#pragma once
// DDS plumbing shared by the client and the server: topic names, the participant factory that keeps traffic on
// this machine, and the QoS of every endpoint (docs/service.md documents them for other implementations).
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <string>

#include "c2g/protocol/dds_options.hpp"

namespace c2g {
namespace dds {

// The service's topics carry the protocol version (idl/c2g.idl's PROTOCOL_VERSION), so that peers of two versions
// never match; the hello topic has none (its type never changes, idl/c2g_hello.idl).
constexpr const char* kRequestTopic = "c2g/v3/request";  // c2g::msg::Request, clients -> servers
constexpr const char* kReplyTopic = "c2g/v3/reply";      // c2g::msg::Reply, servers -> clients
constexpr const char* kStatusTopic = "c2g/v3/status";    // c2g::msg::ServerStatus, keyed by server_id
constexpr const char* kHelloTopic = "c2g/hello";         // c2g::hello::Hello, keyed by server_id
// The protocol version spoken here: the IDL's constant (checked against the topic names in dds.cpp).
constexpr unsigned kProtocolVersion = 3;

// Requests routed to one server travel in that server's partition, so that only it receives them (a 10 MB upload
// is not delivered to every server). Partition names may hold wildcards: server ids must not contain * ? [ ].
inline std::string server_partition(const std::string& server_id) { return "c2g.server." + server_id; }
// A c2g client's reply reader is in its own partition, where each server has a writer for it: replies reach only
// the client that asked (docs/service.md). Client ids must not contain * ? [ ] either.
inline std::string client_partition(const std::string& client_id) { return "c2g.client." + client_id; }
// The client id of a client partition's name; false for any other partition.
bool client_of_partition(const std::string& partition, std::string* client_id);
// Non-empty, without partition wildcards.
bool valid_partition_id(const std::string& id);

// Creates a participant as described above, with `listener` (discovery callbacks only) when given; nullptr (and
// *error) on failure.
eprosima::fastdds::dds::DomainParticipant* create_participant(
    const ParticipantOptions& opt, std::string* error,
    eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr);
// The service's topics on `p`, their types registered under the IDL names ("c2g::msg::Request", ...).
struct Topics {
  eprosima::fastdds::dds::Topic* request = nullptr;
  eprosima::fastdds::dds::Topic* reply = nullptr;
  eprosima::fastdds::dds::Topic* status = nullptr;
  eprosima::fastdds::dds::Topic* hello = nullptr;
  bool ok() const { return request && reply && status && hello; }
};
Topics create_topics(eprosima::fastdds::dds::DomainParticipant* p);
// Deletes the participant's entities and the participant.
void delete_participant(eprosima::fastdds::dds::DomainParticipant* p);

// QoS of the request and reply endpoints: RELIABLE, VOLATILE, KEEP_ALL, dynamic payload memory (preallocation
// would reserve the types' 10 MB worst-case size for every sample), 50 ms heartbeats (late joiners of other
// vendors catch up quickly).
eprosima::fastdds::dds::DataWriterQos rpc_writer_qos();
eprosima::fastdds::dds::DataReaderQos rpc_reader_qos();
// Status endpoints: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 per server (keyed), so a new client sees every
// running server at once.
eprosima::fastdds::dds::DataWriterQos status_writer_qos();
eprosima::fastdds::dds::DataReaderQos status_reader_qos();

// Rendezvous (highest random weight) score of a server for a key: every client picks the same server for a key
// without coordination, and only the keys of a server that leaves move.
uint64_t rendezvous_score(const std::string& server_id, const std::string& key);

// 64-bit FNV-1a, for routing scores and quick keys (not for workspace ids).
uint64_t fnv1a64(const void* data, std::size_t n, uint64_t seed = 1469598103934665603ull);

}  // namespace dds
}  // namespace c2g
