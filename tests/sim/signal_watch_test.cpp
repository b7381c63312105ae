// SignalWatch: the two signals are blocked while it lives and unblocked after, also when its
// constructor fails (no descriptor left for the signalfd).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>

#include "sim/output_file.hpp"
#include "sim/signal_watch.hpp"

namespace {

bool blocked(int signo) {
  sigset_t now;
  sigemptyset(&now);
  ::sigprocmask(SIG_BLOCK, nullptr, &now);
  return sigismember(&now, signo) == 1;
}

}  // namespace

TEST(SimSignalWatch, BlocksTheSignalsWhileItLives) {
  ASSERT_FALSE(blocked(SIGTERM));
  {
    kerf::sim::SignalWatch watch;
    EXPECT_GE(watch.fd(), 0);
    EXPECT_TRUE(blocked(SIGTERM));
    EXPECT_TRUE(blocked(SIGINT));
  }
  EXPECT_FALSE(blocked(SIGTERM));
  EXPECT_FALSE(blocked(SIGINT));
}

TEST(SimSignalWatch, AFailedConstructorLeavesTheSignalsUnblocked) {
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_NOFILE, &old), 0);
  rlimit none = old;
  none.rlim_cur = 0;  // no descriptor can be opened: signalfd fails with EMFILE
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &none), 0);
  bool threw = false;
  try {
    kerf::sim::SignalWatch watch;
  } catch (const kerf::sim::OutputError&) {
    threw = true;
  }
  ASSERT_EQ(::setrlimit(RLIMIT_NOFILE, &old), 0);
  EXPECT_TRUE(threw);
  EXPECT_FALSE(blocked(SIGTERM));
  EXPECT_FALSE(blocked(SIGINT));
}
