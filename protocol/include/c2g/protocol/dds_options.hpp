#pragma once
// How a c2g participant is set up (plain options, no Fast DDS types: the client's public header includes this).
// dds.hpp creates participants from them.
#include <cstdint>
#include <string>
#include <vector>

namespace c2g {
namespace dds {

struct ParticipantOptions {
  int domain = -1;  // < 0: C2G_DOMAIN_ID or 0
  std::string name = "c2g";
  // Loopback only (docs/contract.md, "DDS defaults"). Off when an XML profile is given here or in
  // FASTRTPS_DEFAULT_PROFILES_FILE: the profile's default participant then applies unchanged.
  bool localhost_only = true;
  std::string profile_file;
  // Without a profile: UDP on this one IPv4 address only, unicast discovery with initial peers at `peers` (other
  // hosts' listen addresses) and at `listen` itself; never multicast. The default keeps every packet on loopback;
  // another address opens the service to that interface's network (docs/service.md, "Running it on a network").
  std::string listen = "127.0.0.1";
  std::vector<std::string> peers;
  uint32_t shm_segment_bytes = 32u << 20;  // the default 512 kB made a 2 MB sample take 54 ms
  // Fast DDS shared memory beside loopback UDP (C2G_DDS_SHM=1/0 overrides). Off by default: Fast DDS 2.9.1 never
  // notices a peer SIGKILLed while processing a shared-memory message, so its live peers write to its dead port for
  // good (a restarted server got no requests), and its files are 0644 (participants of different users exchange no
  // sample). Loopback UDP was as fast for our samples (docs/benchmarks.md, "Shared memory or UDP").
  bool shared_memory = false;
  uint32_t socket_buffer_bytes = 4u << 20;  // net.core.rmem_max on Debian is often 4 MB; larger fails quietly
  bool intraprocess = true;                 // false: real transports inside one process (tests, benchmarks)
  // DDS Security identity folder (security.hpp); "" = C2G_SECURITY_DIR, else no security.
  std::string security_dir;
};

// Whether a participant made from `opt` uses shared memory: C2G_DDS_SHM (0 or 1) when set, else opt.shared_memory.
// Throws std::invalid_argument for a bad variable.
bool uses_shared_memory(const ParticipantOptions& opt);

// --domain value if >= 0, else C2G_DOMAIN_ID, else 0. Throws std::invalid_argument for a bad variable.
int resolve_domain(int flag);

}  // namespace dds
}  // namespace c2g
