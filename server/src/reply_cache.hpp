#pragma once
// Idempotent answers to re-sent requests: a request (by client id and request id) is new, being answered, or
// answered, in which case the kept reply is sent again. The last `capacity` answers are kept. No DDS in it.
#include <cstddef>
#include <deque>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <unordered_map>

namespace c2g::server {

template <typename Reply>
class ReplyCache {
 public:
  enum class Seen { kNew, kInProgress, kAnswered };

  explicit ReplyCache(std::size_t capacity) : capacity_(capacity) {}

  static std::string key(const std::string& client_id, unsigned long long request_id) {
    return client_id + "#" + std::to_string(request_id);
  }

  // A new key is marked in progress (kNew); a key being answered is kInProgress; an answered one is kAnswered, with
  // its reply in *reply.
  Seen begin(const std::string& key, std::shared_ptr<const Reply>* reply) {
    std::lock_guard<std::mutex> lk(mu_);
    if (in_progress_.count(key)) return Seen::kInProgress;
    auto it = answers_.find(key);
    if (it != answers_.end()) {
      *reply = it->second;
      return Seen::kAnswered;
    }
    in_progress_.insert(key);
    return Seen::kNew;
  }

  // The request is answered: no longer in progress; its reply kept when `keep` (the oldest answer goes when full).
  void finish(const std::string& key, std::shared_ptr<const Reply> reply, bool keep) {
    std::lock_guard<std::mutex> lk(mu_);
    in_progress_.erase(key);
    if (!keep || capacity_ == 0) return;
    if (answers_.emplace(key, std::move(reply)).second) order_.push_back(key);
    while (order_.size() > capacity_) {
      answers_.erase(order_.front());
      order_.pop_front();
    }
  }

  std::size_t size() const {
    std::lock_guard<std::mutex> lk(mu_);
    return answers_.size();
  }

 private:
  const std::size_t capacity_;
  mutable std::mutex mu_;
  std::unordered_map<std::string, std::shared_ptr<const Reply>> answers_;
  std::deque<std::string> order_;
  std::set<std::string> in_progress_;
};

}  // namespace c2g::server
