// run_concurrently: every task once, all of them even when some throw, and the error of the
// task listed first whichever thread threw first.
#include "pipeline/concurrent.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace kerf::pipeline {
namespace {

std::vector<std::function<void()>> counting_tasks(std::vector<std::atomic<int>>& runs) {
  std::vector<std::function<void()>> tasks;
  for (size_t i = 0; i < runs.size(); ++i) tasks.emplace_back([&runs, i] { ++runs[i]; });
  return tasks;
}

TEST(RunConcurrently, RunsEveryTaskOnce) {
  for (unsigned threads : {0u, 1u, 2u, 3u, 16u}) {
    std::vector<std::atomic<int>> runs(50);
    run_concurrently(counting_tasks(runs), threads);
    for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i], 1) << "task " << i << ", " << threads << " threads";
  }
  run_concurrently({}, 4);  // nothing to do: no thread, no error
}

TEST(RunConcurrently, OneThreadRunsTheTasksInOrderOnTheCaller) {
  std::vector<size_t> order;
  std::vector<std::thread::id> where;
  std::vector<std::function<void()>> tasks;
  for (size_t i = 0; i < 8; ++i)
    tasks.emplace_back([&, i] {
      order.push_back(i);
      where.push_back(std::this_thread::get_id());
    });
  run_concurrently(tasks, 1);
  ASSERT_EQ(order.size(), 8u);
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(order[i], i);
    EXPECT_EQ(where[i], std::this_thread::get_id());
  }
}

TEST(RunConcurrently, TwoThreadsRunTwoTasksAtOnce) {
  // Each of the two tasks waits for the other to have begun: one thread alone never ends.
  std::atomic<int> begun{0};
  auto meet = [&] {
    ++begun;
    begun.notify_all();
    for (int b = begun; b < 2; b = begun) begun.wait(b);
  };
  const std::vector<std::function<void()>> tasks = {meet, meet};
  run_concurrently(tasks, 2);
  EXPECT_EQ(begun, 2);
}

TEST(RunConcurrently, RethrowsTheFirstListedFailureAfterEveryTaskHasRun) {
  // Task 7 throws before task 3 does (task 3 waits for it), on two threads: the error of
  // task 3, the one listed first, is the one rethrown, and every other task still ran.
  std::vector<std::atomic<int>> runs(10);
  std::atomic<bool> seven_threw{false};
  std::vector<std::function<void()>> tasks = counting_tasks(runs);
  tasks[3] = [&] {
    seven_threw.wait(false);
    throw std::runtime_error("task 3");
  };
  tasks[7] = [&] {
    seven_threw = true;
    seven_threw.notify_all();
    throw std::runtime_error("task 7");
  };
  try {
    run_concurrently(tasks, 2);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "task 3");
  }
  for (size_t i = 0; i < runs.size(); ++i) {
    if (i == 3 || i == 7) continue;
    EXPECT_EQ(runs[i], 1) << "task " << i;
  }
}

}  // namespace
}  // namespace kerf::pipeline
