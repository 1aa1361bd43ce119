#include "c2g/server/path_policy.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <stdexcept>

#include "c2g/common/status.hpp"
#include "c2g/workspace/workspace_source.hpp"

namespace c2g::server {

namespace fs = std::filesystem;

namespace {

// `p` equals `root` or lies below it, component by component (so /data/ab is not under /data/a).
bool is_under(const fs::path& p, const fs::path& root) {
  auto pi = p.begin();
  for (auto ri = root.begin(); ri != root.end(); ++ri, ++pi) {
    if (ri->empty()) continue;  // trailing separator of the root
    if (pi == p.end() || *pi != *ri) return false;
  }
  return true;
}

bool under_any(const fs::path& p, const std::vector<std::string>& roots) {
  for (const auto& r : roots) {
    if (is_under(p, fs::path(r))) return true;
  }
  return false;
}

// Closes the descriptor on every path out.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::vector<std::string> canonical_roots(const std::vector<std::string>& roots) {
  std::vector<std::string> out;
  for (const auto& r : roots) {
    std::error_code ec;
    fs::path c = fs::canonical(r, ec);
    if (ec || !fs::is_directory(c, ec)) throw std::runtime_error("path root " + r + " is not an existing directory");
    out.push_back(c.string());
  }
  return out;
}

std::vector<uint8_t> read_under_roots(const std::string& requested, const std::vector<std::string>& roots) {
  const fs::path p(requested);
  if (roots.empty()) throw InputError("this server has no path roots configured: send the workspace bytes");
  if (!p.is_absolute()) throw InputError("path " + requested + " is not absolute: name server paths in full");
  for (const auto& part : p) {
    if (part == "..") throw InputError("path " + requested + " contains '..'");
  }
  std::vector<std::string> croots = canonical_roots(roots);
  if (!under_any(p.lexically_normal(), croots) && !under_any(p.lexically_normal(), roots))
    throw InputError("path " + requested + " is outside the folders this server reads");

  Fd f;
  f.fd = ::open(requested.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);  // O_NONBLOCK: a FIFO must not hang us
  if (f.fd < 0) throw InputError("cannot open " + requested);
  // Where the open descriptor really points, symlinks resolved.
  std::error_code ec;
  fs::path real = fs::read_symlink("/proc/self/fd/" + std::to_string(f.fd), ec);
  if (ec) throw InputError("cannot resolve " + requested + " (no /proc): path loads are refused");
  if (!under_any(real, croots)) throw InputError("path " + requested + " leads outside the folders this server reads");

  struct stat st {};
  if (::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode)) throw InputError(requested + " is not a regular file");
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size == 0) throw InputError(requested + " is empty");
  if (size > kMaxInputBytes) {
    throw InputError(requested + " is " + std::to_string(size) + " bytes, above the limit of " +
                     std::to_string(kMaxInputBytes));
  }
  std::vector<uint8_t> bytes(size);
  std::size_t got = 0;
  while (got < size) {
    ssize_t n = ::read(f.fd, bytes.data() + got, size - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError("failed reading " + requested);
    got += static_cast<std::size_t>(n);
  }
  return bytes;
}

}  // namespace c2g::server
