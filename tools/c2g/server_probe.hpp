#pragma once
// The quick decision of plan/cmap without --local: is a c2g server there, or does this process plan?
//
// Discovery of a server takes 0.2-1.2 s on loopback (a new participant learns of the server at the server's next
// announcement, once a second), so waiting for it cannot tell "no server" quickly. But every Fast DDS participant
// of a domain binds a well-known UDP port (7400 + 250 domain + 10 + 2 id) on this machine: when none of the
// domain's ports is bound, no server can answer and this process plans at once, without creating a participant.
// With a Fast DDS XML profile (a real network, a discovery server) the server may be elsewhere; then the client
// waits --connect-timeout as before. Header-only, like remote.hpp.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "remote.hpp"

namespace c2g::tool {

enum class LocalParticipants { kNone, kSome, kUnknown };

// Whether a DDS participant of `domain` is bound on this machine (Linux /proc/net/udp and udp6).
inline LocalParticipants local_dds_participants(int domain) {
  const int first = 7400 + 250 * domain + 10;  // metatraffic unicast port of participant id 0
  const int last = 7400 + 250 * domain + 249;  // the domain's port range ends here
  bool readable = false;
  for (const char* table : {"/proc/net/udp", "/proc/net/udp6"}) {
    std::ifstream in(table);
    if (!in) continue;
    readable = true;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      // "  sl  local_address rem_address ...": local_address is HEXIP:HEXPORT.
      std::istringstream f(line);
      std::string slot, local;
      f >> slot >> local;
      const auto colon = local.rfind(':');
      if (colon == std::string::npos) continue;
      const int port = static_cast<int>(std::strtol(local.c_str() + colon + 1, nullptr, 16));
      if (port >= first && port <= last && (port - first) % 2 == 0) return LocalParticipants::kSome;
    }
  }
  return readable ? LocalParticipants::kNone : LocalParticipants::kUnknown;
}

// A connected client when a server answers; nullptr (with a line on stderr saying that this process does the
// work, and why) when the command may run here. Throws InputError under --remote when no server answers.
// The quick decision is skipped under --remote or a --connect-timeout above the fallback default (2 s): then the
// user is waiting for a server that may still be starting.
inline std::unique_ptr<Client> find_server(const RemoteOptions& ro, const std::string& command) {
  constexpr double kFallbackConnectTimeoutS = 2.0;  // RemoteOptions::add_for_fallback's default
  const bool quick = !ro.require && ro.connect_timeout_s <= kFallbackConnectTimeoutS;
  const char* profile = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  const bool loopback_defaults = (profile == nullptr || *profile == '\0') && ro.peers.empty();
  int domain = 0;
  try {
    domain = dds::resolve_domain(ro.domain);
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
  if (quick && loopback_defaults && local_dds_participants(domain) == LocalParticipants::kNone) {
    const std::string why =
        "no c2g server: no DDS participant of domain " + std::to_string(domain) + " runs on this machine";
    std::cerr << "c2g " << command << ": in-process (" << why << ")\n";
    return nullptr;
  }
  auto client = ro.try_connect();
  if (client) {
    std::cerr << "c2g " << command << ": through the c2g server on DDS domain " << domain << "\n";
  } else {
    std::cerr << "c2g " << command << ": in-process (no c2g server answered on DDS domain " << domain << " within "
              << ro.connect_timeout_s << " s)\n";
  }
  return client;
}

}  // namespace c2g::tool
