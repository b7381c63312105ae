// Independent tasks on a few threads (concurrent.hpp).
#include "pipeline/concurrent.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace kerf::pipeline {

void run_concurrently(std::span<const std::function<void()>> tasks, unsigned threads) {
  std::vector<std::exception_ptr> failures(tasks.size());
  std::atomic<size_t> next{0};
  // Tasks are taken in their order, so with one thread they run as listed.
  auto work = [&] {
    for (size_t i = next++; i < tasks.size(); i = next++) {
      try {
        tasks[i]();
      } catch (...) {
        failures[i] = std::current_exception();
      }
    }
  };
  // No more threads than tasks; the caller's thread is one of them.
  const size_t wanted = std::min<size_t>(std::max(threads, 1u), tasks.size());
  const size_t helpers = wanted > 0 ? wanted - 1 : 0;
  std::vector<std::jthread> pool;
  pool.reserve(helpers);
  for (size_t t = 0; t < helpers; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no thread to be had (a process or address-space limit): fewer do the work
    }
  }
  work();
  pool.clear();  // joins
  for (const std::exception_ptr& e : failures)
    if (e) std::rethrow_exception(e);
}

unsigned cores() { return std::max(1u, std::thread::hardware_concurrency()); }

}  // namespace kerf::pipeline
