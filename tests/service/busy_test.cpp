// Bounded work: a full queue answers busy at once, and a client that asked for it retries with backoff.
#include <gtest/gtest.h>

#include <atomic>
#include <future>
#include <thread>

#include "service_test_util.hpp"
#include "worker_pool.hpp"

namespace c2g::test {
namespace {

using S = Status;
using server::WorkerPool;

TEST(WorkerPool, BoundedPushRefusesWhenFullAndStillRunsWhatItTook) {
  WorkerPool pool;
  pool.start(1, 2);
  std::promise<void> release;
  std::shared_future<void> gate = release.get_future().share();
  std::atomic<int> ran{0}, cancelled{0};
  auto job = [&] {
    return WorkerPool::Job{[&, gate] {
                             gate.wait();
                             ++ran;
                           },
                           [&] { ++cancelled; }};
  };
  ASSERT_EQ(pool.push_bounded(job()), WorkerPool::Push::kQueued);  // taken by the worker, which then waits
  while (pool.queued() != 0) std::this_thread::yield();
  EXPECT_EQ(pool.push_bounded(job()), WorkerPool::Push::kQueued);
  EXPECT_EQ(pool.push_bounded(job()), WorkerPool::Push::kQueued);
  EXPECT_EQ(pool.push_bounded(job()), WorkerPool::Push::kFull);  // two waiting: the bound
  EXPECT_EQ(pool.queued(), 2u);
  release.set_value();
  while (ran.load() != 3) std::this_thread::yield();
  EXPECT_EQ(pool.push_bounded(job()), WorkerPool::Push::kQueued);
  pool.stop();
  EXPECT_EQ(ran.load() + cancelled.load(), 4);  // the refused job neither ran nor was cancelled
  EXPECT_EQ(pool.push_bounded(job()), WorkerPool::Push::kStopped);
  EXPECT_EQ(cancelled.load() + ran.load(), 5);
}

// One worker, one waiting request at most; eight 300-goal requests at once (each keeps the worker busy for
// tens of milliseconds): the ones beyond the bound are answered busy, at once.
class Busy : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<ServerProcess>(
        std::vector<std::string>{"--workers", "1", "--max-queued-plans", "1", "--status-period", "0.2"});
    server_->start();
    ASSERT_TRUE(server_->running());
  }
  std::vector<PlanReply> flood(Client& c, const std::string& ws) {
    std::vector<std::vector<double>> goals;
    for (int i = 0; i < 300; ++i) goals.push_back({-3.0 + 0.02 * i, 0.5});
    PlanParams p;
    p.planner = "astar";
    std::vector<std::future<PlanReply>> fs;
    for (int i = 0; i < 8; ++i) fs.push_back(c.plan_async(ws, {1.57, 0}, goals, p));
    std::vector<PlanReply> out;
    for (auto& f : fs) out.push_back(f.get());
    return out;
  }
  std::unique_ptr<ServerProcess> server_;
};

TEST_F(Busy, FullQueueAnswersBusyAtOnce) {
  Client c(client_options());
  ASSERT_TRUE(c.connect(20.0)) << c.last_error() << "\nserver log:\n" << server_->log();
  auto ws = c.load_workspace(planar_upload(5, 0));
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  int busy = 0, ok = 0;
  for (const auto& r : flood(c, ws.workspace_id)) {
    if (r.status == S::kBusy) {
      ++busy;
      EXPECT_NE(r.message.find("max_queued_plans"), std::string::npos) << r.message;
      EXPECT_TRUE(r.results.empty());
    } else {
      ++ok;
    }
  }
  EXPECT_GE(busy, 1);
  // At least the first is served. Whether a second one waits depends on when the worker takes the first off the
  // queue: when all eight arrive before that, the first fills the queue and the rest are busy (seen once in three
  // ctest runs on 2026-12-20, after faster collision checks shortened each request).
  EXPECT_GE(ok, 1);
  EXPECT_EQ(ok + busy, 8);
  EXPECT_STREQ(to_string(S::kBusy), "busy");
}

TEST_F(Busy, ClientThatAskedRetriesUntilServed) {
  ClientOptions o = client_options();
  o.busy_retry_s = 60;
  Client c(o);
  ASSERT_TRUE(c.connect(20.0)) << c.last_error() << "\nserver log:\n" << server_->log();
  auto ws = c.load_workspace(planar_upload(5, 0));
  ASSERT_EQ(ws.status, S::kOk) << ws.message;
  for (const auto& r : flood(c, ws.workspace_id)) {
    EXPECT_EQ(r.status, S::kOk) << to_string(r.status) << ": " << r.message;
    EXPECT_EQ(r.results.size(), 300u);
  }
}

}  // namespace
}  // namespace c2g::test
