// run_isolated: the work's bytes come back, and every way a child can die is named.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <thread>
#include <vector>

#include "formats/isolated_call.hpp"

namespace kerf::formats {
namespace {

ChildLimits quick() {
  ChildLimits l;
  l.cpu_seconds = 1;
  l.wall_seconds = 20;
  l.memory_bytes = size_t{256} << 20;
  return l;
}

TEST(IsolatedCall, ReturnsTheWorksBytesEvenMoreThanAPipeHolds) {
  const std::string big(3 << 20, 'k');  // far over the 64 KiB a pipe buffers
  const ChildResult r = run_isolated(quick(), [&] { return big + "end"; });
  ASSERT_EQ(r.status, ChildStatus::Done);
  EXPECT_EQ(r.output.size(), big.size() + 3);
  EXPECT_EQ(r.output.substr(r.output.size() - 3), "end");
}

TEST(IsolatedCall, ASegfaultIsACrashAndTheParentLives) {
  const ChildResult r = run_isolated(quick(), []() -> std::string {
    std::raise(SIGSEGV);
    return "unreached";
  });
  EXPECT_EQ(r.status, ChildStatus::Crashed);
  EXPECT_EQ(r.signal, SIGSEGV);
  EXPECT_EQ(describe_signal(r.signal), "segmentation fault (SIGSEGV)");
}

TEST(IsolatedCall, AnAbortIsReportedAsSuch) {
  const ChildResult r = run_isolated(quick(), []() -> std::string { std::abort(); });
  EXPECT_EQ(r.status, ChildStatus::Aborted);
}

TEST(IsolatedCall, AnEndlessLoopHitsTheCpuLimit) {
  const ChildResult r = run_isolated(quick(), []() -> std::string {
    volatile unsigned long n = 0;
    while (true) n = n + 1;
  });
  EXPECT_EQ(r.status, ChildStatus::CpuLimit);
}

TEST(IsolatedCall, ARunawayAllocationHitsTheMemoryLimit) {
  const ChildResult r = run_isolated(quick(), [] {
    std::vector<std::vector<char>> hog;
    for (int i = 0; i < 64; ++i) hog.emplace_back(size_t{64} << 20, 'x');  // 4 GiB in all
    return std::to_string(hog.size());
  });
  EXPECT_EQ(r.status, ChildStatus::OutOfMemory);
}

TEST(IsolatedCall, AChildThatBlocksIsKilledAtTheWallLimit) {
  ChildLimits l = quick();
  l.wall_seconds = 0.5;
  const ChildResult r = run_isolated(l, [] {
    ::sleep(30);
    return std::string("late");
  });
  EXPECT_EQ(r.status, ChildStatus::TimedOut);
}

TEST(IsolatedCall, WorksFromSeveralThreadsAtOnce) {  // kerf plan -j N reads meshes in parallel
  std::vector<std::thread> threads;
  std::vector<ChildResult> results(4);
  for (size_t i = 0; i < results.size(); ++i)
    threads.emplace_back([&, i] { results[i] = run_isolated(quick(), [i] { return std::to_string(i); }); });
  for (auto& t : threads) t.join();
  for (size_t i = 0; i < results.size(); ++i) {
    EXPECT_EQ(results[i].status, ChildStatus::Done);
    EXPECT_EQ(results[i].output, std::to_string(i));
  }
}

}  // namespace
}  // namespace kerf::formats
