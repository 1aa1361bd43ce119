#include "c2g/protocol/content_hash.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace c2g {

namespace {

// SHA-256 over pieces fed one after another.
class Digest {
 public:
  Digest() : ctx_(EVP_MD_CTX_new(), EVP_MD_CTX_free) {
    if (!ctx_ || EVP_DigestInit_ex(ctx_.get(), EVP_sha256(), nullptr) != 1)
      throw std::runtime_error("OpenSSL: cannot start a SHA-256 digest");
  }
  void bytes(const void* p, std::size_t n) {
    if (n > 0 && EVP_DigestUpdate(ctx_.get(), p, n) != 1) throw std::runtime_error("OpenSSL: SHA-256 update failed");
  }
  // Unsigned 64-bit little-endian.
  void u64(uint64_t v) {
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
    bytes(b, sizeof b);
  }
  // IEEE-754 binary64, little-endian.
  void f64(double v) {
    uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    u64(u);
  }
  // Length (u64) then the bytes.
  void str(const void* p, std::size_t n) {
    u64(n);
    bytes(p, n);
  }
  void str(const std::string& s) { str(s.data(), s.size()); }
  std::string hex32() {
    unsigned char md[EVP_MAX_MD_SIZE];
    unsigned int n = 0;
    if (EVP_DigestFinal_ex(ctx_.get(), md, &n) != 1) throw std::runtime_error("OpenSSL: SHA-256 final failed");
    return to_hex(md, std::min(n, 16u));
  }
  static std::string to_hex(const unsigned char* p, std::size_t n) {
    static const char* digits = "0123456789abcdef";
    std::string out;
    for (std::size_t i = 0; i < n; ++i) {
      out += digits[p[i] >> 4];
      out += digits[p[i] & 15];
    }
    return out;
  }

 private:
  std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> ctx_;
};

bool ends_with(const std::string& name, const char* suffix) {
  const std::size_t n = std::strlen(suffix);
  if (name.size() < n) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::tolower(static_cast<unsigned char>(name[name.size() - n + i])) != suffix[i]) return false;
  }
  return true;
}

// tag, robot, kind, the numbers of the source fields in IDL order (c2g/params/workspace_params.hpp), those of the
// robot source's (robot_params.hpp: has_base, base), data, path: docs/service.md writes this out.
std::string content_hash(const char* tag, const std::string& robot, const WorkspaceParams& c, const uint8_t* data,
                         std::size_t n, const std::string& path) {
  Digest d;
  d.bytes(tag, std::strlen(tag));
  d.str(robot);
  d.str(c.kind);
  // A number as itself, a vector as its numbers, an optional vector as 1 or 0 and its numbers (zeros when unset).
  auto digest = [&d](const FieldInfo&, const auto& value, const auto&) {
    using T = std::decay_t<decltype(value)>;
    if constexpr (std::is_arithmetic_v<T>) {
      d.f64(static_cast<double>(value));
    } else if constexpr (is_optional_field<T>::value) {
      d.f64(value ? 1.0 : 0.0);
      for (double v : value.value_or(typename T::value_type{})) d.f64(v);
    } else {
      for (double v : value) d.f64(v);
    }
  };
  for_each_field(static_cast<const SourceParams&>(c), digest);
  for_each_field(static_cast<const RobotSourceParams&>(c), digest);
  d.str(data, n);
  d.str(path);
  return d.hex32();
}

}  // namespace

std::string resolve_workspace_kind(const std::string& kind, const std::string& name) {
  if (!kind.empty()) return kind;
  for (const char* ext : {".bt", ".ot"}) {
    if (ends_with(name, ext)) return "octomap";
  }
  for (const char* ext : {".depth.png", "_depth.png"}) {
    if (ends_with(name, ext)) return "depth";
  }
  return "image";
}

WorkspaceParams canonical_params(const WorkspaceParams& p, const std::string& name) {
  WorkspaceParams c = p;
  c.kind = resolve_workspace_kind(p.kind, name);
  zeros_to_defaults(static_cast<SourceParams*>(&c));
  // Every field the kind does not use is zero; -0.0 and 0.0 are one value (their bits differ).
  for_each_field(static_cast<SourceParams&>(c), [&c](const FieldInfo& f, auto& value, const auto&) {
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(value)>>) {
      value = used_by_kind(f, c.kind) ? value + 0 : 0;
    } else {
      for (double& v : value) v = used_by_kind(f, c.kind) ? v + 0.0 : 0.0;
    }
  });
  for_each_field(static_cast<RobotSourceParams&>(c), [](const FieldInfo&, auto& value, const auto&) {
    if (value)
      for (double& v : *value) v += 0.0;
  });
  return c;
}

std::string workspace_id(const std::string& robot_text, const WorkspaceParams& canon,
                         const std::vector<uint8_t>& bytes) {
  return "ws-" + content_hash("c2g-ws-v2", robot_text, canon, bytes.data(), bytes.size(), "");
}

std::string robot_identity(const WorkspaceUpload& up, const std::string& robot_text) {
  if (up.robot_files.empty()) return robot_text;
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& f : up.robot_files) files.push_back({f.name, sha256_hex(f.data.data(), f.data.size())});
  std::sort(files.begin(), files.end());
  std::string out = robot_text;
  for (const auto& [name, sha] : files) out += std::string("\0file ", 6) + name + " " + sha;
  return out;
}

std::string upload_key(const WorkspaceUpload& up) {
  const std::string robot = robot_identity(up, up.robot_yaml.empty() ? up.robot : up.robot_yaml);
  return "up-" + content_hash("c2g-up-v2", robot, canonical_params(up, up.name), up.data.data(), up.data.size(),
                              up.data.empty() ? up.path : "");
}

std::string sha256_hex(const void* data, std::size_t n) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_Digest(data, n, md, &len, EVP_sha256(), nullptr) != 1) throw std::runtime_error("OpenSSL: SHA-256 failed");
  return Digest::to_hex(md, len);
}

}  // namespace c2g
