// Disk cache of CMapTable (cmap_table_cache.hpp).
#include "c2g/cmap/cmap_table_cache.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace c2g {

namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'C', '2', 'G', 'T', 'A', 'B', 'L', 'E'};
constexpr uint32_t kTableFormat = 1;                  // bump when CMapTable's construction changes
constexpr uint64_t kMaxFolderBytes = 1ull << 30;      // least recently used tables go beyond this
constexpr std::size_t kMaxTableBytes = 512ull << 20;  // larger tables are not written

std::atomic<uint64_t> g_hits{0}, g_misses{0}, g_writes{0};

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// Checksum over whole 8-byte words and the tail (fast enough for tens of MB).
struct Checksum {
  uint64_t h = 1469598103934665603ull;
  void add(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      uint64_t w;
      std::memcpy(&w, p + i, 8);
      h = (h ^ w) * 1099511628211ull;
      h ^= h >> 29;
    }
    for (; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
};

// Serialises into memory; the checksum is taken over the whole buffer (as the reader does).
class Writer {
 public:
  void raw(const void* p, std::size_t n) {
    const auto* c = static_cast<const char*>(p);
    buf.insert(buf.end(), c, c + n);
  }
  template <typename T>
  void pod(const T& v) {
    raw(&v, sizeof v);
  }
  template <typename T>
  void vec(const std::vector<T>& v) {
    pod(static_cast<uint64_t>(v.size()));
    raw(v.data(), v.size() * sizeof(T));
  }
  std::vector<char> buf;
};

class Reader {
 public:
  Reader(const char* data, std::size_t size) : p_(data), end_(data + size) {}
  bool raw(void* dst, std::size_t n) {
    if (n == 0) return true;  // an empty vector's data() may be null, which memcpy must not get
    if (static_cast<std::size_t>(end_ - p_) < n) return false;
    std::memcpy(dst, p_, n);
    p_ += n;
    return true;
  }
  template <typename T>
  bool pod(T* v) {
    return raw(v, sizeof *v);
  }
  template <typename T>
  bool vec(std::vector<T>* v, uint64_t max_items) {
    uint64_t n = 0;
    if (!pod(&n) || n > max_items || n * sizeof(T) > static_cast<uint64_t>(end_ - p_)) return false;
    v->resize(n);
    return raw(v->data(), n * sizeof(T));
  }
  std::size_t left() const { return static_cast<std::size_t>(end_ - p_); }

 private:
  const char* p_;
  const char* end_;
};

fs::path table_path(const std::string& dir, const std::string& key) {
  char name[64];
  std::snprintf(name, sizeof name, "cmap-table-v%u-%016llx.bin", kTableFormat,
                static_cast<unsigned long long>(fnv1a(key)));
  return fs::path(dir) / name;
}

// Removes the least recently used tables until the folder's tables fit kMaxFolderBytes.
void trim_folder(const fs::path& dir) {
  std::error_code ec;
  std::vector<std::pair<fs::file_time_type, fs::path>> files;
  uint64_t total = 0;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("cmap-table-", 0) != 0 || e.path().extension() != ".bin") continue;
    const uint64_t size = e.file_size(ec);
    if (ec) continue;
    total += size;
    files.emplace_back(e.last_write_time(ec), e.path());
  }
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    if (total <= kMaxFolderBytes) break;
    const uint64_t size = fs::file_size(f.second, ec);
    if (fs::remove(f.second, ec)) total -= size;
  }
}

}  // namespace

std::string table_cache_dir() {
  const char* dir = std::getenv("C2G_CACHE_DIR");
  if (dir && *dir) return std::string(dir) == "none" ? "" : dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return (fs::path(xdg) / "c2g").string();
  if (const char* home = std::getenv("HOME"); home && *home) return (fs::path(home) / ".cache" / "c2g").string();
  return "";
}

bool CMapTableFile::write(const std::string& path, const std::string& key, const CMapTable& t) {
  Writer w;
  w.raw(kMagic, sizeof kMagic);
  w.pod(kTableFormat);
  w.pod(static_cast<uint64_t>(key.size()));
  w.raw(key.data(), key.size());
  w.vec(t.n_);
  w.vec(t.limits_);
  w.raw(t.origin_.data(), 3 * sizeof(double));
  w.raw(t.voxel_.data(), 3 * sizeof(double));
  w.raw(t.size_.data(), 3 * sizeof(int));
  w.vec(t.static_mask_);
  w.pod(static_cast<uint64_t>(t.bodies_.size()));
  for (const auto& b : t.bodies_) {
    w.pod(b.prefix);
    w.vec(b.offsets);
    w.vec(b.cells);
  }
  Checksum sum;
  sum.add(w.buf.data(), w.buf.size());
  w.pod(sum.h);
  // Written whole under a name of this process, then renamed: readers see the old file or the new one.
  const std::string tmp = path + "." + std::to_string(::getpid()) + ".tmp";
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out.write(w.buf.data(), static_cast<std::streamsize>(w.buf.size()));
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      return false;
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) fs::remove(tmp, ec);
  return !ec;
}

std::shared_ptr<const CMapTable> CMapTableFile::read(const std::string& path, const std::string& key) {
  // Mapped, not read into a buffer: page faults are what a 10 MB table costs here (twice, with a copy).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return nullptr;
  struct stat st {};
  const bool sized = ::fstat(fd, &st) == 0 && st.st_size > 0;
  void* map = sized
                  ? ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0)
                  : MAP_FAILED;
  ::close(fd);
  if (map == MAP_FAILED) return nullptr;
  struct Unmap {
    void* p;
    std::size_t n;
    ~Unmap() { ::munmap(p, n); }
  } unmap{map, static_cast<std::size_t>(st.st_size)};
  const char* data = static_cast<const char*>(map);
  const std::size_t size = unmap.n;
  if (size < sizeof kMagic + sizeof(uint64_t)) return nullptr;
  const std::size_t body = size - sizeof(uint64_t);
  Checksum sum;
  sum.add(data, body);
  uint64_t stored = 0;
  std::memcpy(&stored, data + body, sizeof stored);
  if (stored != sum.h) return nullptr;

  Reader r(data, body);
  char magic[8];
  uint32_t format = 0;
  uint64_t key_size = 0;
  if (!r.raw(magic, sizeof magic) || std::memcmp(magic, kMagic, sizeof magic) != 0) return nullptr;
  if (!r.pod(&format) || format != kTableFormat) return nullptr;
  if (!r.pod(&key_size) || key_size != key.size()) return nullptr;
  std::string stored_key(key_size, '\0');
  if (!r.raw(stored_key.data(), key_size) || stored_key != key) return nullptr;

  std::shared_ptr<CMapTable> t(new CMapTable());
  const uint64_t limit = r.left();
  if (!r.vec(&t->n_, 8) || !r.vec(&t->limits_, 8) || t->n_.size() != t->limits_.size()) return nullptr;
  if (!r.raw(t->origin_.data(), 3 * sizeof(double)) || !r.raw(t->voxel_.data(), 3 * sizeof(double)) ||
      !r.raw(t->size_.data(), 3 * sizeof(int)))
    return nullptr;
  uint64_t cells = 1, voxels = 1, bodies = 0;
  for (int n : t->n_) cells *= static_cast<uint64_t>(std::max(n, 0));
  for (int k = 0; k < 3; ++k) voxels *= static_cast<uint64_t>(std::max(t->size_[k], 0));
  if (!r.vec(&t->static_mask_, limit) || t->static_mask_.size() != cells) return nullptr;
  if (!r.pod(&bodies) || bodies > 16) return nullptr;
  for (uint64_t i = 0; i < bodies; ++i) {
    CMapTable::BodyTable b;
    if (!r.pod(&b.prefix) || b.prefix < 0 || b.prefix > static_cast<int>(t->n_.size())) return nullptr;
    if (!r.vec(&b.offsets, limit) || !r.vec(&b.cells, limit)) return nullptr;
    // The sweep indexes with these: check the structure so that a bad file cannot read out of bounds.
    uint64_t prefix_cells = 1;
    for (int j = 0; j < b.prefix; ++j) prefix_cells *= static_cast<uint64_t>(t->n_[j]);
    if (b.offsets.size() != voxels + 1 || b.offsets.front() != 0 || b.offsets.back() != b.cells.size()) return nullptr;
    for (std::size_t v = 0; v + 1 < b.offsets.size(); ++v)
      if (b.offsets[v] > b.offsets[v + 1]) return nullptr;
    for (uint32_t c : b.cells)
      if (c >= prefix_cells) return nullptr;
    t->bodies_.push_back(std::move(b));
  }
  if (r.left() != 0) return nullptr;
  return t;
}

std::shared_ptr<const CMapTable> load_cached_table(const std::string& key) {
  const std::string dir = table_cache_dir();
  if (dir.empty()) return nullptr;
  const fs::path path = table_path(dir, key);
  auto t = CMapTableFile::read(path.string(), key);
  if (!t) {
    ++g_misses;
    return nullptr;
  }
  ++g_hits;
  std::error_code ec;
  fs::last_write_time(path, fs::file_time_type::clock::now(), ec);  // recently used: kept by trim_folder
  return t;
}

void store_cached_table(const std::string& key, const CMapTable& table) {
  const std::string dir = table_cache_dir();
  if (dir.empty() || table.memory_bytes() > kMaxTableBytes) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return;
  if (CMapTableFile::write(table_path(dir, key).string(), key, table)) {
    ++g_writes;
    trim_folder(dir);
  }
}

TableCacheStats table_cache_stats() {
  TableCacheStats s;
  s.disk_hits = g_hits;
  s.disk_misses = g_misses;
  s.disk_writes = g_writes;
  return s;
}

}  // namespace c2g
