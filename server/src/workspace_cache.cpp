#include "c2g/server/workspace_cache.hpp"

namespace c2g::server {

std::shared_ptr<CachedWorkspace> WorkspaceCache::get(const std::string& id) {
  std::lock_guard<std::mutex> lk(mu_);
  auto it = index_.find(id);
  if (it == index_.end()) {
    ++misses_;
    return nullptr;
  }
  ++hits_;
  ++(*it->second)->hits;
  lru_.splice(lru_.begin(), lru_, it->second);
  return lru_.front();
}

std::shared_ptr<CachedWorkspace> WorkspaceCache::peek(const std::string& id) const {
  std::lock_guard<std::mutex> lk(mu_);
  auto it = index_.find(id);
  return it == index_.end() ? nullptr : *it->second;
}

std::vector<std::string> WorkspaceCache::put(std::shared_ptr<CachedWorkspace> entry) {
  std::lock_guard<std::mutex> lk(mu_);
  auto it = index_.find(entry->id);
  if (it != index_.end()) {
    bytes_ -= (*it->second)->bytes;
    lru_.erase(it->second);
    index_.erase(it);
  }
  lru_.push_front(entry);
  index_[entry->id] = lru_.begin();
  bytes_ += entry->bytes;
  return evict_locked(entry->id);
}

std::vector<std::string> WorkspaceCache::resize(const std::string& id, std::size_t bytes) {
  std::lock_guard<std::mutex> lk(mu_);
  auto it = index_.find(id);
  if (it == index_.end()) return {};
  bytes_ = bytes_ - (*it->second)->bytes + bytes;
  (*it->second)->bytes = bytes;
  return evict_locked(id);
}

std::vector<std::string> WorkspaceCache::set_shared_bytes(std::size_t bytes, const std::string& keep) {
  std::lock_guard<std::mutex> lk(mu_);
  shared_ = bytes;
  return evict_locked(keep);
}

std::vector<std::string> WorkspaceCache::evict_locked(const std::string& keep) {
  std::vector<std::string> out;
  auto it = lru_.end();
  while (bytes_ + shared_ > capacity_ && it != lru_.begin()) {
    --it;
    if ((*it)->id == keep) continue;
    bytes_ -= (*it)->bytes;
    out.push_back((*it)->id);
    index_.erase((*it)->id);
    it = lru_.erase(it);
    ++evictions_;
  }
  return out;
}

bool WorkspaceCache::erase(const std::string& id) {
  std::lock_guard<std::mutex> lk(mu_);
  auto it = index_.find(id);
  if (it == index_.end()) return false;
  bytes_ -= (*it->second)->bytes;
  lru_.erase(it->second);
  index_.erase(it);
  return true;
}

CacheStats WorkspaceCache::stats() const {
  std::lock_guard<std::mutex> lk(mu_);
  CacheStats s;
  s.hits = hits_;
  s.misses = misses_;
  s.evictions = evictions_;
  s.bytes = bytes_ + shared_;
  s.shared_bytes = shared_;
  s.capacity = capacity_;
  for (const auto& e : lru_) {
    CachedWorkspace c = *e;
    c.scene.reset();
    c.learned.reset();
    s.entries.push_back(std::move(c));
  }
  return s;
}

std::size_t WorkspaceCache::size() const {
  std::lock_guard<std::mutex> lk(mu_);
  return lru_.size();
}

}  // namespace c2g::server
