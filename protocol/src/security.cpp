#include "c2g/protocol/security.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace c2g {
namespace dds {

namespace fs = std::filesystem;

std::string resolve_security_dir(const std::string& flag) {
  if (!flag.empty()) return flag;
  const char* env = std::getenv("C2G_SECURITY_DIR");
  return env ? std::string(env) : std::string();
}

namespace {

// Fast DDS reads the files itself when the participant is created and then reports only "cannot create": check
// them here so that the message names the file.
std::string file_uri(const fs::path& dir, const char* name, const char* what) {
  fs::path p = dir / name;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) {
    throw std::runtime_error("security folder " + dir.string() + ": missing " + name + " (" + what +
                             "; scripts/make_security.sh makes it)");
  }
  if (!std::ifstream(p)) throw std::runtime_error("security folder " + dir.string() + ": cannot read " + name);
  return "file://" + p.string();
}

void set_property(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& name,
                  const std::string& value) {
  auto& props = qos.properties().properties();
  for (auto& p : props) {
    if (p.name() == name) {
      p.value() = value;
      return;
    }
  }
  props.emplace_back(name, value);
}

}  // namespace

void apply_security(eprosima::fastdds::dds::DomainParticipantQos& qos, const std::string& dir) {
  std::error_code ec;
  fs::path d = fs::absolute(dir, ec);
  if (ec || !fs::is_directory(d, ec)) throw std::runtime_error("security folder " + dir + " is not a directory");
  d = d.lexically_normal();

  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  std::vector<std::pair<std::string, std::string>> props = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {auth + "identity_ca", file_uri(d, "identity_ca.pem", "the identity CA's certificate")},
      {auth + "identity_certificate", file_uri(d, "cert.pem", "this participant's certificate")},
      {auth + "private_key", file_uri(d, "key.pem", "this participant's private key")},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {access + "permissions_ca", file_uri(d, "permissions_ca.pem", "the permissions CA's certificate")},
      {access + "governance", file_uri(d, "governance.p7s", "the signed governance document")},
      {access + "permissions", file_uri(d, "permissions.p7s", "this participant's signed permissions")},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
  // A revocation list is optional: make_security.sh writes one once an identity was revoked.
  if (fs::is_regular_file(d / "identity_crl.pem", ec)) {
    props.emplace_back(auth + "identity_crl", file_uri(d, "identity_crl.pem", "the identity CA's revocation list"));
  }
  for (const auto& [name, value] : props) set_property(qos, name, value);
}

}  // namespace dds
}  // namespace c2g
