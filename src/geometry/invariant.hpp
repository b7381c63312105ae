// Invariant checks: KERF_ASSERT(cond, what) tests a condition that holds unless kerf itself
// has a bug (never bad input: that is an exception for the user). Checked in Debug builds
// (NDEBUG not defined) and in any build configured with -DKERF_INVARIANTS=ON; elsewhere the
// condition is compiled but never evaluated. A failed check throws InvariantError naming
// the file, line, condition and what was expected, so a test sees it as a failure.
// Not here: validating input (formats/, geometry::build_outline).
#pragma once

#include <stdexcept>
#include <string>

namespace kerf {

#if !defined(NDEBUG) || defined(KERF_INVARIANTS)
inline constexpr bool kInvariantsOn = true;
#else
inline constexpr bool kInvariantsOn = false;
#endif

class InvariantError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] inline void invariant_failed(const char* cond, const char* file, int line, const std::string& what) {
  throw InvariantError(std::string(file) + ":" + std::to_string(line) + ": invariant `" + cond + "` failed: " + what);
}

}  // namespace kerf

#define KERF_ASSERT(cond, what)                                                                  \
  do {                                                                                           \
    if constexpr (::kerf::kInvariantsOn) {                                                       \
      if (!(cond)) ::kerf::invariant_failed(#cond, __FILE__, __LINE__, what);                   \
    }                                                                                            \
  } while (0)
