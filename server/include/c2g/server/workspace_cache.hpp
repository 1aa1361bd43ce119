#pragma once
// Per-workspace cache of planning scenes and their learned contexts, bounded in bytes, least recently used out first.
// The bound covers the entries (each scene's grid, C-map, checker and distance fields, its encoding and goal
// functions: CachedWorkspace::bytes) and the bytes all entries share (the C-map tables: set_shared_bytes). Entries
// are shared pointers: a query that holds one keeps planning while it is evicted.
#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <mutex>
#include <string>
#include <unordered_map>
#include <vector>

namespace c2g {
class LearnedContext;
class PlanningScene;
}  // namespace c2g

namespace c2g::server {

struct CachedWorkspace {
  std::string id;
  std::string robot;  // robot name (or "inline")
  std::string description;
  std::shared_ptr<const PlanningScene> scene;
  std::shared_ptr<const LearnedContext> learned;  // null without a model for the robot
  std::size_t bytes = 0;
  uint64_t hits = 0;
};

struct CacheStats {
  uint64_t hits = 0, misses = 0, evictions = 0;
  std::size_t bytes = 0, capacity = 0;   // bytes: the entries' and the shared bytes, all counted against capacity
  std::size_t shared_bytes = 0;          // of which shared by all entries (C-map tables)
  std::vector<CachedWorkspace> entries;  // most recently used first (scene pointers left empty)
};

class WorkspaceCache {
 public:
  explicit WorkspaceCache(std::size_t capacity_bytes) : capacity_(capacity_bytes) {}

  // Counts a hit or a miss and marks the entry most recently used.
  std::shared_ptr<CachedWorkspace> get(const std::string& id);
  // No counting, no reordering.
  std::shared_ptr<CachedWorkspace> peek(const std::string& id) const;
  // Inserts or replaces; evicts least recently used entries until the total fits. An entry larger than the
  // whole capacity is kept alone (the workspace just loaded is always usable once). Returns evicted ids.
  std::vector<std::string> put(std::shared_ptr<CachedWorkspace> entry);
  // Re-measures an entry whose size grew (an encoding was computed) and evicts others if needed.
  std::vector<std::string> resize(const std::string& id, std::size_t bytes);
  // Sets the bytes held for all entries (the C-map tables) and evicts entries if needed (all but `keep`).
  std::vector<std::string> set_shared_bytes(std::size_t bytes, const std::string& keep = "");
  bool erase(const std::string& id);
  CacheStats stats() const;
  std::size_t size() const;

 private:
  std::vector<std::string> evict_locked(const std::string& keep);
  mutable std::mutex mu_;
  std::size_t capacity_;
  std::size_t bytes_ = 0, shared_ = 0;
  uint64_t hits_ = 0, misses_ = 0, evictions_ = 0;
  std::list<std::shared_ptr<CachedWorkspace>> lru_;  // front = most recent
  std::unordered_map<std::string, std::list<std::shared_ptr<CachedWorkspace>>::iterator> index_;
};

}  // namespace c2g::server
