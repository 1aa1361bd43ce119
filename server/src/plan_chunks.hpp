#pragma once
// A plan request as fairly queued work: its goals in chunks of `chunk` goals, queued as one request in the asking
// client's lane of the pool (worker_pool.hpp), so that a 100-goal request is served a chunk at a time between the
// other clients' requests. The last chunk to finish (or to be cancelled at shutdown) summarises the request and
// calls `done`, once. No DDS here: the server and the in-process tests use it alike.
#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "c2g/server/planning_service.hpp"
#include "worker_pool.hpp"

namespace c2g::server {

// kQueued: `done` will be called (from a worker, or from stop()). kStopped: `done` has been called already, every
// goal answered "shutting down". kFull: nothing was queued and `done` will not be called (answer busy).
inline WorkerPool::Push queue_plan(WorkerPool& pool, PlanningService& service, const std::string& lane,
                                   std::shared_ptr<PlanBatch> batch, std::size_t chunk,
                                   std::function<void(PlanOutcome)> done) {
  struct Shared {
    std::shared_ptr<PlanBatch> batch;
    std::atomic<std::size_t> left{0};  // chunks not finished
    std::function<void(PlanOutcome)> done;
  };
  const std::size_t n = batch->goals.size();
  chunk = std::max<std::size_t>(chunk, 1);
  auto sh = std::make_shared<Shared>();
  sh->batch = std::move(batch);
  sh->done = std::move(done);
  sh->left = (n + chunk - 1) / chunk;
  PlanningService* svc = &service;
  if (n == 0) {  // prepare_plan refuses such a request; answered here all the same
    sh->done(svc->finish_plan(*sh->batch));
    return WorkerPool::Push::kQueued;
  }
  std::vector<WorkerPool::Job> jobs;
  for (std::size_t b = 0; b < n; b += chunk) {
    const std::size_t e = std::min(n, b + chunk);
    auto finish_one = [sh, svc] {
      if (--sh->left == 0) sh->done(svc->finish_plan(*sh->batch));
    };
    auto run = [sh, svc, b, e, finish_one] {
      try {
        svc->plan_goals(*sh->batch, b, e);
      } catch (const std::exception& ex) {  // a worker thread must not die of one request
        for (std::size_t i = b; i < e; ++i) {
          sh->batch->results[i] = PlanResult{};
          sh->batch->results[i].status = Status::kInternalError;
          sh->batch->results[i].message = std::string("internal error: ") + ex.what();
        }
      }
      finish_one();
    };
    auto cancel = [sh, svc, b, e, finish_one] {
      svc->refuse_goals(*sh->batch, b, e);
      finish_one();
    };
    jobs.push_back({run, cancel});
  }
  return pool.push_group(lane, std::move(jobs));
}

}  // namespace c2g::server
