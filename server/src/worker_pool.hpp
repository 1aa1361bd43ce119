#pragma once
// A fixed pool of threads taking jobs from one queue. stop() does not run what is still queued: it calls each
// queued job's `cancel` instead (the server answers those requests "shutting down"), then waits for the running
// jobs and joins. The queue may be bounded (push_bounded): a full queue refuses at once instead of growing.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace c2g::server {

class WorkerPool {
 public:
  struct Job {
    std::function<void()> run, cancel;
  };

  // capacity: most jobs waiting (not running) that push_bounded accepts; 0 = no bound.
  void start(int n, std::size_t capacity = 0) {
    capacity_ = capacity;
    for (int i = 0; i < n; ++i) threads_.emplace_back([this] { loop(); });
  }
  enum class Push { kQueued, kFull, kStopped };
  // As push(), but kFull (the job neither runs nor is cancelled) when `capacity` jobs are waiting.
  Push push_bounded(Job job) {
    {
      std::lock_guard<std::mutex> lk(mu_);
      if (!stopping_) {
        if (capacity_ > 0 && jobs_.size() >= capacity_) return Push::kFull;
        jobs_.push_back(std::move(job));
        cv_.notify_one();
        return Push::kQueued;
      }
    }
    if (job.cancel) job.cancel();
    return Push::kStopped;
  }
  std::size_t queued() const {
    std::lock_guard<std::mutex> lk(mu_);
    return jobs_.size();
  }
  std::size_t capacity() const { return capacity_; }
  // False (and the job's cancel runs here) once stop() has begun.
  bool push(Job job) {
    {
      std::lock_guard<std::mutex> lk(mu_);
      if (!stopping_) {
        jobs_.push_back(std::move(job));
        cv_.notify_one();
        return true;
      }
    }
    if (job.cancel) job.cancel();
    return false;
  }
  void stop() {
    std::deque<Job> left;
    {
      std::lock_guard<std::mutex> lk(mu_);
      stopping_ = true;
      left.swap(jobs_);
    }
    cv_.notify_all();
    for (auto& j : left) {
      if (j.cancel) j.cancel();
    }
    for (auto& t : threads_) t.join();
    threads_.clear();
  }
  std::size_t threads() const { return threads_.size(); }

 private:
  void loop() {
    while (true) {
      Job job;
      {
        std::unique_lock<std::mutex> lk(mu_);
        cv_.wait(lk, [&] { return stopping_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      job.run();
    }
  }
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::size_t capacity_ = 0;
  std::deque<Job> jobs_;
  std::vector<std::thread> threads_;
  bool stopping_ = false;
};

}  // namespace c2g::server
