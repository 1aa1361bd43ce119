#pragma once
// DDS Security for c2g participants: one identity folder (made by scripts/make_security.sh, docs/service.md)
// turns on the builtin authentication (PKI-DH), access control (Access-Permissions) and encryption (AES-GCM-GMAC)
// plugins of Fast DDS.
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <string>

namespace c2g {
namespace dds {

// The folder given (a flag or config key) if not empty, else the environment variable C2G_SECURITY_DIR, else ""
// (no security).
std::string resolve_security_dir(const std::string& flag);

// Sets the participant properties of the three builtin plugins from `dir`, which must hold identity_ca.pem,
// permissions_ca.pem, cert.pem, key.pem, governance.p7s and permissions.p7s (identity_crl.pem is used when present).
// Throws std::runtime_error naming the folder and the first missing or unreadable file.
void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& dir);

}  // namespace dds
}  // namespace c2g
