#pragma once
// A fixed pool of threads taking jobs from per-client lanes, round-robin: each lane (a client id) gets one job in
// turn, so one client's backlog cannot starve another client's single request. A request may be a group of jobs
// (a multi-goal plan split into chunks, plan_chunks.hpp) that joins its lane in one piece and is served chunk by
// chunk between the other lanes' jobs.
//
// The bound counts requests waiting for a worker (a group counts once, until its first job starts): a full pool
// refuses at once (push_bounded, push_group) instead of growing. stop() does not run what is still queued: it
// calls each queued job's `cancel` instead (the server answers those requests "shutting down"), then waits for
// the running jobs and joins.
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace c2g::server {

class WorkerPool {
 public:
  struct Job {
    std::function<void()> run, cancel;
  };

  // capacity: most requests waiting (not started) that push_bounded / push_group accept; 0 = no bound.
  void start(int n, std::size_t capacity = 0) {
    capacity_ = capacity;
    for (int i = 0; i < n; ++i) threads_.emplace_back([this] { loop(); });
  }
  enum class Push { kQueued, kFull, kStopped };
  // One request of lane `lane`. kFull (the job neither runs nor is cancelled) when `capacity` requests wait;
  // kStopped (its cancel has run) once stop() has begun.
  Push push_bounded(Job job, const std::string& lane = "") {
    std::vector<Job> one;
    one.push_back(std::move(job));
    return push_group(lane, std::move(one));
  }
  // One request made of `jobs` (run in this order, possibly on several threads at once), all or none.
  Push push_group(const std::string& lane, std::vector<Job> jobs) { return add(lane, std::move(jobs), true); }
  // Unbounded (for answers that are ready already); false once stop() has begun (the job's cancel has run).
  bool push(Job job, const std::string& lane = "") {
    std::vector<Job> one;
    one.push_back(std::move(job));
    return add(lane, std::move(one), false) == Push::kQueued;
  }
  // Requests waiting for a worker.
  std::size_t queued() const {
    std::lock_guard<std::mutex> lk(mu_);
    return waiting_;
  }
  std::size_t capacity() const { return capacity_; }
  void stop() {
    std::map<std::string, std::deque<Entry>> left;
    {
      std::lock_guard<std::mutex> lk(mu_);
      stopping_ = true;
      left.swap(lanes_);
      turn_.clear();
      waiting_ = 0;
    }
    cv_.notify_all();
    for (auto& [lane, entries] : left) {
      for (auto& e : entries) {
        if (e.job.cancel) e.job.cancel();
      }
    }
    for (auto& t : threads_) t.join();
    threads_.clear();
  }
  std::size_t threads() const { return threads_.size(); }

 private:
  struct Entry {
    Job job;
    bool opens_request = false;  // the first job of a bounded request: it stops waiting when this one starts
  };

  Push add(const std::string& lane, std::vector<Job> jobs, bool bounded) {
    {
      std::lock_guard<std::mutex> lk(mu_);
      if (!stopping_) {
        if (jobs.empty()) return Push::kQueued;
        if (bounded && capacity_ > 0 && waiting_ >= capacity_) return Push::kFull;
        auto& q = lanes_[lane];
        if (q.empty()) turn_.push_back(lane);
        for (std::size_t i = 0; i < jobs.size(); ++i) q.push_back({std::move(jobs[i]), bounded && i == 0});
        if (bounded) ++waiting_;
        cv_.notify_all();
        return Push::kQueued;
      }
    }
    for (auto& j : jobs) {
      if (j.cancel) j.cancel();
    }
    return Push::kStopped;
  }

  void loop() {
    while (true) {
      Job job;
      {
        std::unique_lock<std::mutex> lk(mu_);
        cv_.wait(lk, [&] { return stopping_ || !turn_.empty(); });
        if (turn_.empty()) return;
        // The lane whose turn it is gives one job and goes to the back of the line if it has more.
        const std::string lane = std::move(turn_.front());
        turn_.pop_front();
        auto it = lanes_.find(lane);
        Entry e = std::move(it->second.front());
        it->second.pop_front();
        if (it->second.empty()) {
          lanes_.erase(it);
        } else {
          turn_.push_back(lane);
        }
        if (e.opens_request) --waiting_;
        job = std::move(e.job);
      }
      job.run();
    }
  }

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::size_t capacity_ = 0;
  std::size_t waiting_ = 0;                         // bounded requests none of whose jobs has started
  std::map<std::string, std::deque<Entry>> lanes_;  // only lanes with jobs
  std::deque<std::string> turn_;                    // each lane of lanes_ once, in serving order
  std::vector<std::thread> threads_;
  bool stopping_ = false;
};

}  // namespace c2g::server
