#pragma once
// DDS plumbing shared by the client and the server: topic names, the participant factory that keeps traffic on
// this machine, and the QoS of every endpoint (docs/service.md documents them for other implementations).
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <string>

namespace c2g {
namespace dds {

constexpr const char* kRequestTopic = "c2g/request";  // c2g::msg::Request, clients -> servers
constexpr const char* kReplyTopic = "c2g/reply";      // c2g::msg::Reply, servers -> clients
constexpr const char* kStatusTopic = "c2g/status";    // c2g::msg::ServerStatus, keyed by server_id

// Requests routed to one server travel in that server's partition, so that only it receives them (a 10 MB upload
// is not delivered to every server). Partition names may hold wildcards: server ids must not contain * ? [ ].
inline std::string server_partition(const std::string& server_id) { return "c2g.server." + server_id; }

struct ParticipantOptions {
  int domain = -1;  // < 0: C2G_DOMAIN_ID or 0
  std::string name = "c2g";
  // Loopback only (DESIGN.md section 2). Off when an XML profile is given here or in
  // FASTRTPS_DEFAULT_PROFILES_FILE: the profile's default participant then applies unchanged.
  bool localhost_only = true;
  std::string profile_file;
  uint32_t shm_segment_bytes = 32u << 20;   // the default 512 kB made a 2 MB sample take 54 ms
  uint32_t socket_buffer_bytes = 4u << 20;  // net.core.rmem_max on Debian is often 4 MB; larger fails quietly
  bool intraprocess = true;                 // false: real transports inside one process (tests, benchmarks)
  // DDS Security identity folder (security.hpp); "" = C2G_SECURITY_DIR, else no security.
  std::string security_dir;
};

// --domain value if >= 0, else C2G_DOMAIN_ID, else 0. Throws std::invalid_argument for a bad variable.
int resolve_domain(int flag);

// Creates a participant as described above; nullptr (and *error) on failure.
eprosima::fastdds::dds::DomainParticipant* create_participant(const ParticipantOptions& opt, std::string* error);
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
