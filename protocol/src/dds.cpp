#include "c2g/protocol/dds.hpp"

#include <arpa/inet.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/attributes/LibrarySettingsAttributes.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <memory>
#include <stdexcept>

#include "c2g/hello/c2g_helloPubSubTypes.h"
#include "c2g/msg/c2gPubSubTypes.h"
#include "c2g/protocol/security.hpp"
#include "c2g/protocol/type_support.hpp"

namespace c2g {
namespace dds {

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

bool valid_partition_id(const std::string& id) { return !id.empty() && id.find_first_of("*?[]") == std::string::npos; }

bool client_of_partition(const std::string& partition, std::string* client_id) {
  static const std::string prefix = client_partition("");
  if (partition.compare(0, prefix.size(), prefix) != 0) return false;
  *client_id = partition.substr(prefix.size());
  return valid_partition_id(*client_id);
}

bool uses_shared_memory(const ParticipantOptions& opt) {
  const char* env = std::getenv("C2G_DDS_SHM");
  if (!env || !*env) return opt.shared_memory;
  const std::string v = env;
  if (v != "0" && v != "1")
    throw std::invalid_argument("bad C2G_DDS_SHM: " + v + " (0 = UDP on loopback only, 1 = shared memory too)");
  return v == "1";
}

int resolve_domain(int flag) {
  // 232 is the largest domain whose well-known ports stay below 65535.
  if (flag > 232) throw std::invalid_argument("DDS domain " + std::to_string(flag) + " is out of range (0-232)");
  if (flag >= 0) return flag;
  const char* env = std::getenv("C2G_DOMAIN_ID");
  if (env == nullptr || *env == '\0') return 0;
  char* end = nullptr;
  long v = std::strtol(env, &end, 10);
  // 232 is the largest domain whose well-known ports stay below 65535.
  if (*end != '\0' || v < 0 || v > 232) throw std::invalid_argument(std::string("bad C2G_DOMAIN_ID: ") + env);
  return static_cast<int>(v);
}

DomainParticipant* create_participant(const ParticipantOptions& opt, std::string* error,
                                      DomainParticipantListener* listener) {
  int domain = 0;
  try {
    domain = resolve_domain(opt.domain);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return nullptr;
  }
  auto* factory = DomainParticipantFactory::get_instance();
  if (!opt.intraprocess) {
    // Must precede the first participant of the process to take effect.
    eprosima::fastrtps::LibrarySettingsAttributes lib;
    lib.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
    eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(lib);
  }
  if (!opt.profile_file.empty() && factory->load_XML_profiles_file(opt.profile_file) != ReturnCode_t::RETCODE_OK) {
    if (error) *error = "cannot load Fast DDS profile " + opt.profile_file;
    return nullptr;
  }
  const char* env_profile = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  bool use_profile = !opt.localhost_only || !opt.profile_file.empty() || (env_profile && *env_profile);

  // Reads FASTRTPS_DEFAULT_PROFILES_FILE now: otherwise get_default_participant_qos() returns the built-in defaults
  // (multicast discovery on every interface) and the profile is silently ignored.
  factory->load_profiles();
  DomainParticipantQos qos;
  factory->get_default_participant_qos(qos);  // the XML default profile when one is loaded
  qos.name(opt.name);
  bool shm_on = false;
  try {
    shm_on = uses_shared_memory(opt);
  } catch (const std::invalid_argument& e) {
    if (error) *error = e.what();
    return nullptr;
  }
  if (!use_profile) {
    Locator_t meta, self;
    std::vector<Locator_t> peers;
    auto ipv4 = [&](const std::string& a, const char* what, Locator_t* loc) {
      in_addr parsed{};
      if (::inet_pton(AF_INET, a.c_str(), &parsed) != 1) {
        if (error) *error = std::string(what) + " '" + a + "' is not an IPv4 address";
        return false;
      }
      return IPLocator::setIPv4(*loc, a);
    };
    if (!ipv4(opt.listen, "listen address", &meta) || !ipv4(opt.listen, "listen address", &self)) return nullptr;
    for (const auto& a : opt.peers) {
      Locator_t p;
      if (!ipv4(a, "peer address", &p)) return nullptr;
      peers.push_back(p);
    }
    peers.push_back(self);
    auto& builtin = qos.wire_protocol().builtin;
    // Shorter lease than the default 20 s: a killed server leaves the matched sets within a few seconds.
    builtin.discovery_config.leaseDuration = eprosima::fastrtps::Duration_t(6, 0);
    builtin.discovery_config.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(1, 0);
    // Unicast discovery on the listen address, no multicast: a non-empty metatraffic unicast list keeps Fast DDS
    // from adding the multicast discovery locator; port 0 is filled with the well-known port of this participant.
    meta.port = 0;
    builtin.metatrafficUnicastLocatorList.clear();
    builtin.metatrafficUnicastLocatorList.push_back(meta);
    builtin.metatrafficMulticastLocatorList.clear();
    builtin.initialPeersList.clear();
    for (const auto& p : peers) builtin.initialPeersList.push_back(p);
    // Initial peers cover participant ids 0..15 (maxInitialPeersRange); a participant with a higher id is still
    // found because it announces itself to the lower ids (the servers start first).
    builtin.discovery_config.initial_announcements.count = 5;

    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    shm->segment_size(opt.shm_segment_bytes);
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.push_back(opt.listen);
    udp->sendBufferSize = opt.socket_buffer_bytes;
    udp->receiveBufferSize = opt.socket_buffer_bytes;
    udp->maxInitialPeersRange = 16;
    qos.transport().use_builtin_transports = false;
    qos.transport().user_transports.clear();
    if (shm_on) qos.transport().user_transports.push_back(shm);
    qos.transport().user_transports.push_back(udp);
    qos.transport().send_socket_buffer_size = opt.socket_buffer_bytes;
    qos.transport().listen_socket_buffer_size = opt.socket_buffer_bytes;
  }
  std::string security = resolve_security_dir(opt.security_dir);
  if (!security.empty()) {
    try {
      apply_security(qos, security);
    } catch (const std::exception& e) {
      if (error) *error = e.what();
      return nullptr;
    }
  }
  // The listener only gets discovery callbacks (they ignore the mask): entities have listeners of their own.
  DomainParticipant* p =
      factory->create_participant(static_cast<DomainId_t>(domain), qos, listener, StatusMask::none());
  if (p == nullptr && error) {
    *error = "cannot create a DDS participant on domain " + std::to_string(domain);
    if (!security.empty()) *error += " with security folder " + security + " (see the Fast DDS security errors above)";
  }
  return p;
}

static_assert(kProtocolVersion == c2g::msg::PROTOCOL_VERSION, "dds.hpp's topic names follow idl/c2g.idl's version");

Topics create_topics(DomainParticipant* p) {
  // Checked: a malformed sample from any participant is dropped, not thrown into the listener (type_support.hpp).
  TypeSupport request(new CheckedType<c2g::msg::RequestPubSubType>());
  TypeSupport reply(new CheckedType<c2g::msg::ReplyPubSubType>());
  TypeSupport status(new CheckedType<c2g::msg::ServerStatusPubSubType>());
  TypeSupport hello(new CheckedType<c2g::hello::HelloPubSubType>());
  Topics t;
  if (request.register_type(p) != ReturnCode_t::RETCODE_OK || reply.register_type(p) != ReturnCode_t::RETCODE_OK ||
      status.register_type(p) != ReturnCode_t::RETCODE_OK || hello.register_type(p) != ReturnCode_t::RETCODE_OK)
    return t;
  t.request = p->create_topic(kRequestTopic, request.get_type_name(), TOPIC_QOS_DEFAULT);
  t.reply = p->create_topic(kReplyTopic, reply.get_type_name(), TOPIC_QOS_DEFAULT);
  t.status = p->create_topic(kStatusTopic, status.get_type_name(), TOPIC_QOS_DEFAULT);
  t.hello = p->create_topic(kHelloTopic, hello.get_type_name(), TOPIC_QOS_DEFAULT);
  return t;
}

void delete_participant(DomainParticipant* p) {
  if (p == nullptr) return;
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
}

namespace {
void common_writer(DataWriterQos& q) {
  q.reliability().kind = RELIABLE_RELIABILITY_QOS;
  q.reliability().max_blocking_time = eprosima::fastrtps::Duration_t(2, 0);
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
  q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 50u * 1000u * 1000u);
}
void common_reader(DataReaderQos& q) {
  q.reliability().kind = RELIABLE_RELIABILITY_QOS;
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE;
}
void keep_all(ResourceLimitsQosPolicy& r) {
  r.max_samples = 5000;
  r.max_instances = 1;
  r.max_samples_per_instance = 5000;
  r.allocated_samples = 16;
}
}  // namespace

DataWriterQos rpc_writer_qos() {
  DataWriterQos q = DATAWRITER_QOS_DEFAULT;
  common_writer(q);
  q.durability().kind = VOLATILE_DURABILITY_QOS;
  q.history().kind = KEEP_ALL_HISTORY_QOS;
  keep_all(q.resource_limits());
  return q;
}

DataReaderQos rpc_reader_qos() {
  DataReaderQos q = DATAREADER_QOS_DEFAULT;
  common_reader(q);
  q.durability().kind = VOLATILE_DURABILITY_QOS;
  q.history().kind = KEEP_ALL_HISTORY_QOS;
  keep_all(q.resource_limits());
  return q;
}

DataWriterQos status_writer_qos() {
  DataWriterQos q = DATAWRITER_QOS_DEFAULT;
  common_writer(q);
  q.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  q.history().kind = KEEP_LAST_HISTORY_QOS;
  q.history().depth = 1;
  return q;
}

DataReaderQos status_reader_qos() {
  DataReaderQos q = DATAREADER_QOS_DEFAULT;
  common_reader(q);
  q.durability().kind = TRANSIENT_LOCAL_DURABILITY_QOS;
  q.history().kind = KEEP_LAST_HISTORY_QOS;
  q.history().depth = 1;
  q.resource_limits().max_instances = 64;
  q.resource_limits().max_samples = 64;
  q.resource_limits().max_samples_per_instance = 1;
  q.resource_limits().allocated_samples = 4;
  return q;
}

uint64_t fnv1a64(const void* data, std::size_t n, uint64_t seed) {
  const auto* p = static_cast<const unsigned char*>(data);
  uint64_t h = seed;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

uint64_t rendezvous_score(const std::string& server_id, const std::string& key) {
  std::string s = server_id + '\0' + key;
  uint64_t h = fnv1a64(s.data(), s.size());
  // FNV's low bits mix poorly for similar inputs: finish with a splitmix64 round.
  h += 0x9e3779b97f4a7c15ull;
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ull;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

}  // namespace dds
}  // namespace c2g
