// Per-client fairness and shutdown of queued work, in this process (no DDS): the worker pool's round-robin lanes
// (worker_pool.hpp) and multi-goal plans queued in chunks (plan_chunks.hpp) over a real PlanningService. One
// worker held by a gate job while the work is queued makes every ordering deterministic: the assertions are on
// order and counts, never on time (the waits are bounded only so that a bug cannot hang the test).
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <future>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "c2g/server/planning_service.hpp"
#include "plan_chunks.hpp"
#include "service_test_util.hpp"
#include "worker_pool.hpp"

namespace c2g::test {
namespace {

using server::GoalsQuery;
using server::PlanningService;
using server::PlanOutcome;
using server::ServiceOptions;
using server::WorkerPool;
using Push = WorkerPool::Push;

// A job that holds a worker until released, so that everything queued meanwhile waits.
class Gate {
 public:
  WorkerPool::Job job() {
    return {[this] {
              running_.set_value();
              open_.wait();
            },
            nullptr};
  }
  void wait_running() { running_.get_future().wait(); }
  void release() { release_.set_value(); }

 private:
  std::promise<void> running_, release_;
  std::shared_future<void> open_ = release_.get_future().share();
};

// Tags in the order their jobs (or requests) finished.
class Recorder {
 public:
  void add(const std::string& tag) {
    std::lock_guard<std::mutex> lk(mu_);
    order_.push_back(tag);
    cv_.notify_all();
  }
  // True once n tags were recorded (false after a generous bound: a lost completion, not a slow one).
  bool wait_for(std::size_t n) {
    std::unique_lock<std::mutex> lk(mu_);
    return cv_.wait_for(lk, std::chrono::minutes(5), [&] { return order_.size() >= n; });
  }
  std::vector<std::string> order() const {
    std::lock_guard<std::mutex> lk(mu_);
    return order_;
  }

 private:
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::vector<std::string> order_;
};

WorkerPool::Job record(Recorder& r, const std::string& tag) {
  return {[&r, tag] { r.add(tag); }, [&r, tag] { r.add("cancelled " + tag); }};
}

TEST(FairPool, LanesAreServedInTurn) {
  WorkerPool pool;
  pool.start(1);
  Gate gate;
  ASSERT_TRUE(pool.push(gate.job(), "gate"));
  gate.wait_running();
  Recorder r;
  for (int i = 0; i < 6; ++i) ASSERT_EQ(pool.push_bounded(record(r, "a" + std::to_string(i)), "A"), Push::kQueued);
  ASSERT_EQ(pool.push_bounded(record(r, "b0"), "B"), Push::kQueued);
  ASSERT_EQ(pool.push_bounded(record(r, "c0"), "C"), Push::kQueued);
  ASSERT_EQ(pool.push_bounded(record(r, "c1"), "C"), Push::kQueued);
  EXPECT_EQ(pool.queued(), 9u);
  gate.release();
  ASSERT_TRUE(r.wait_for(9));
  pool.stop();
  // Plain FIFO would run a0..a5 first: the lanes take turns, each in its own order.
  EXPECT_EQ(r.order(), (std::vector<std::string>{"a0", "b0", "c0", "a1", "c1", "a2", "a3", "a4", "a5"}));
}

TEST(FairPool, BoundCountsWaitingRequestsNotChunks) {
  WorkerPool pool;
  pool.start(1, 2);
  Recorder r;
  // A request whose first chunk holds the worker: once started it no longer waits, its other chunk does.
  Gate gate;
  std::vector<WorkerPool::Job> held;
  held.push_back(gate.job());
  held.push_back(record(r, "held-rest"));
  ASSERT_EQ(pool.push_group("A", std::move(held)), Push::kQueued);
  gate.wait_running();
  EXPECT_EQ(pool.queued(), 0u);
  std::vector<WorkerPool::Job> ten, five;
  for (int i = 0; i < 10; ++i) ten.push_back(record(r, "a" + std::to_string(i)));
  for (int i = 0; i < 5; ++i) five.push_back(record(r, "b" + std::to_string(i)));
  EXPECT_EQ(pool.push_group("A", std::move(ten)), Push::kQueued);
  EXPECT_EQ(pool.queued(), 1u);  // ten chunks, one request
  EXPECT_EQ(pool.push_group("B", std::move(five)), Push::kQueued);
  EXPECT_EQ(pool.queued(), 2u);
  EXPECT_EQ(pool.push_bounded(record(r, "refused"), "C"), Push::kFull);
  gate.release();
  ASSERT_TRUE(r.wait_for(16));
  EXPECT_EQ(pool.queued(), 0u);
  EXPECT_EQ(pool.push_bounded(record(r, "c0"), "C"), Push::kQueued);
  ASSERT_TRUE(r.wait_for(17));
  pool.stop();
  for (const auto& t : r.order()) EXPECT_NE(t, "refused");
}

ServiceOptions options() {
  ServiceOptions o;
  o.robots_dir = C2G_SOURCE_DIR "/models/robots";
  o.models_dir = "/nonexistent";  // astar only
  return o;
}

Config q2(double a, double b) { return Config((Eigen::VectorXd(2) << a, b).finished()); }

GoalsQuery query(const std::string& id, Config start, int goals) {
  GoalsQuery q;
  q.workspace_id = id;
  q.start = std::move(start);
  for (int i = 0; i < goals; ++i) q.goals.push_back(q2(-3.0 + 6.0 * (i % 97) / 97.0, 1.0 + 0.001 * i));
  return q;
}

// Client A queues five 100-goal plans, then client B one single-goal plan, on one worker.
class FairPlans : public ::testing::Test {
 protected:
  void SetUp() override {
    ws_ = svc_.load(planar_upload(41, 0)).workspace_id;  // an empty picture: every goal plans
    ASSERT_FALSE(ws_.empty());
    pool_.start(1, 64);
    ASSERT_TRUE(pool_.push(gate_.job(), "gate"));
    gate_.wait_running();
  }
  void TearDown() override { pool_.stop(); }

  // Queues the workload with A's and B's requests in lanes a_lane and b_lane; returns B's query.
  GoalsQuery queue(const std::string& a_lane, const std::string& b_lane) {
    for (int i = 0; i < kARequests; ++i)
      submit(a_lane, "A" + std::to_string(i), query(ws_, q2(0.5, -1.0 - 0.01 * i), 100));
    GoalsQuery b = query(ws_, q2(1.5, 0.2), 1);
    submit(b_lane, "B", b);
    return b;
  }
  void submit(const std::string& lane, const std::string& tag, const GoalsQuery& q) {
    PlanOutcome refused;
    auto batch = svc_.prepare_plan(q, &refused);
    ASSERT_TRUE(batch) << refused.message;
    const auto pushed = server::queue_plan(pool_, svc_, lane, batch, 8, [this, tag](PlanOutcome o) {
      {
        std::lock_guard<std::mutex> lk(mu_);
        outcomes_[tag] = std::move(o);
      }
      done_.add(tag);
    });
    ASSERT_EQ(pushed, Push::kQueued);
  }
  PlanOutcome outcome(const std::string& tag) {
    std::lock_guard<std::mutex> lk(mu_);
    return outcomes_.at(tag);
  }

  static constexpr int kARequests = 5;
  PlanningService svc_{options(), "unit"};
  std::string ws_;
  WorkerPool pool_;
  Gate gate_;
  Recorder done_;
  std::mutex mu_;
  std::map<std::string, PlanOutcome> outcomes_;
};

TEST_F(FairPlans, SecondClientsSinglePlanIsServedBeforeTheFirstClientsBacklog) {
  const GoalsQuery b = queue("client-a", "client-b");
  gate_.release();
  ASSERT_TRUE(done_.wait_for(kARequests + 1));
  const auto order = done_.order();
  // B waited for one chunk of A's first request (8 goals), not for A's 500 goals.
  EXPECT_EQ(order.front(), "B");
  for (int i = 0; i < kARequests; ++i) EXPECT_EQ(order[i + 1], "A" + std::to_string(i));  // A's own order kept
  const PlanOutcome ob = outcome("B");
  ASSERT_EQ(ob.status, Status::kOk) << ob.message;
  ASSERT_EQ(ob.results.size(), 1u);
  EXPECT_EQ(ob.results[0].trajectory.front(), b.start);
  EXPECT_EQ(ob.results[0].trajectory.back(), b.goals[0]);
  for (int i = 0; i < kARequests; ++i) {
    const PlanOutcome oa = outcome("A" + std::to_string(i));
    ASSERT_EQ(oa.status, Status::kOk) << oa.message;
    ASSERT_EQ(oa.results.size(), 100u);
    const GoalsQuery qa = query(ws_, q2(0.5, -1.0 - 0.01 * i), 100);
    for (std::size_t g = 0; g < oa.results.size(); ++g) {  // chunks reassembled in goal order
      ASSERT_EQ(oa.results[g].trajectory.front(), qa.start);
      ASSERT_EQ(oa.results[g].trajectory.back(), qa.goals[g]) << "goal " << g;
    }
  }
}

// The same workload in one lane (what one FIFO queue did): B comes last. Shows the workload would starve B.
TEST_F(FairPlans, OneLaneServesInArrivalOrder) {
  queue("", "");
  gate_.release();
  ASSERT_TRUE(done_.wait_for(kARequests + 1));
  EXPECT_EQ(done_.order().back(), "B");
}

// Shutdown: queued requests are answered "shutting down" without planning a goal.
TEST_F(FairPlans, ShutdownAnswersQueuedWorkWithoutPlanningIt) {
  queue("client-a", "client-b");
  std::thread stopper([this] {
    svc_.shutdown();
    pool_.stop();  // cancels the queued chunks here, then waits for the gate
  });
  ASSERT_TRUE(done_.wait_for(kARequests + 1));
  gate_.release();
  stopper.join();
  for (const auto& tag : done_.order()) {
    const PlanOutcome o = outcome(tag);
    EXPECT_EQ(o.status, Status::kInternalError) << tag;
    ASSERT_FALSE(o.results.empty()) << tag;
    for (const auto& g : o.results) {
      EXPECT_EQ(g.status, Status::kInternalError) << tag;
      EXPECT_NE(g.message.find("shutting down"), std::string::npos) << g.message;
      EXPECT_TRUE(g.trajectory.empty()) << tag;
    }
  }
  EXPECT_EQ(pool_.push_bounded({[] {}, nullptr}, "late"), Push::kStopped);
}

}  // namespace
}  // namespace c2g::test
