#pragma once
// Disk cache of the fast C-map builder's tables (CMapTable), so that a one-shot process (`c2g plan`) reads the
// table of its robot and grid geometry instead of spending about 0.6 s building it.
//
// Folder: $C2G_CACHE_DIR, else $XDG_CACHE_HOME/c2g, else $HOME/.cache/c2g; C2G_CACHE_DIR=none turns the cache
// off. One file per table, named by a hash of its key (cmap_table_key: the robot's definition, base included, and
// the grid geometry) with the whole key stored inside and compared on reading; a checksum covers the file. The
// in-memory tables are a CMapTables object of the caller's (cmap_builder.hpp). Files are written whole and renamed
// into place, so concurrent processes never see a partial file; a file that does not match or does not check is
// ignored (and replaced). The least recently used files go when the folder's tables pass 1 GB.
//
// kTableFormat below must change whenever CMapTable's construction changes, so that no process reads a table made
// by an older builder.
#include <cstdint>
#include <memory>
#include <string>

#include "c2g/cmap/cmap_builder.hpp"

namespace c2g {

// "" when the cache is off (C2G_CACHE_DIR=none, or no HOME).
std::string table_cache_dir();

// The cached table for `key`, or nullptr when there is none (or it is unreadable, stale or corrupt).
std::shared_ptr<const CMapTable> load_cached_table(const std::string& key);
// Writes `table` for `key`; failures (read-only folder, full disk) only mean no cache.
void store_cached_table(const std::string& key, const CMapTable& table);

// Process-wide counts, for messages and tests.
struct TableCacheStats {
  uint64_t disk_hits = 0, disk_misses = 0, disk_writes = 0;
};
TableCacheStats table_cache_stats();

// Reads and writes the private parts of CMapTable (a friend of it).
class CMapTableFile {
 public:
  static bool write(const std::string& path, const std::string& key, const CMapTable& table);
  static std::shared_ptr<const CMapTable> read(const std::string& path, const std::string& key);
};

}  // namespace c2g
