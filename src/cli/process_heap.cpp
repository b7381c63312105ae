#include "cli/process_heap.hpp"

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdlib>

#include "timing/huge_pages.hpp"

namespace kerf::cli {
namespace {

// glibc's malloc maps every block over 128 KiB (up to 32 MiB as it adapts) afresh and
// returns freed heap over 128 KiB to the kernel, so a plan's large vectors fault their pages
// in again and again; and every page is faulted in 4 KiB at a time, dear on a virtual
// machine. So: blocks up to 64 MiB come from the heap, freed heap up to 256 MiB past the
// huge-page stretch is kept for reuse, and the heap is grown once by that stretch, untouched,
// and the stretch asked for transparent huge pages (2 MiB). Gear at 10^5 vertices, default
// outputs: 40 k minor faults -> 24 k (thresholds) -> 1.8 k (huge pages), CPU 1.43 -> 0.84 s
// (fastest of 3), peak +10 MB; the 10^5 sheet DXF read 0.53 -> 0.31 s CPU (docs/performance.md,
// End to end and Reading).
constexpr int kMmapThresholdBytes = 64 << 20;
constexpr size_t kKeptFreeBytes = size_t{256} << 20;
// The stretch is address space until it is touched, so it can cover the largest reads: the
// 10^6-entity sheet DXF peaks at 760 MB, and with 160 MiB of huge pages (the size until
// 2026-12-24) it read in 5.2 s of CPU, with 1 GiB in 3.9 s. It takes at most a quarter of the
// address-space limit (--max-memory), which must leave room for the threads' stacks, Cairo and
// the libraries' own maps.
constexpr size_t kHugeHeapMaxBytes = size_t{1} << 30;
constexpr size_t kLimitShareDivisor = 4;
constexpr size_t kFirstBlockBytes = size_t{32} << 20;  // below the mmap threshold: from the heap
constexpr int kDefaultTopPadBytes = 128 << 10;         // glibc's (mallopt(3))
// One arena for every thread: kerf plan renders a file's outputs on several threads, and
// each further arena is mapped afresh in 4 KiB pages, outside the huge-page stretch. Wavy at
// 10^5 vertices, default outputs, two threads: 8.8 k minor faults -> 1.9 k, CPU 0.79 ->
// 0.72 s, peak 129 -> 110 MB, wall 0.55 -> 0.52 s (fastest of 3, idle machine); the
// threads' few large allocations do not contend for the one lock.
constexpr int kArenas = 1;

// The huge-page stretch under the current address-space limit.
size_t huge_heap_bytes() {
  rlimit as{};
  if (::getrlimit(RLIMIT_AS, &as) != 0 || as.rlim_cur == RLIM_INFINITY) return kHugeHeapMaxBytes;
  return std::min(kHugeHeapMaxBytes, static_cast<size_t>(as.rlim_cur) / kLimitShareDivisor);
}

}  // namespace

void prepare_heap() {
  const size_t stretch = huge_heap_bytes();
  mallopt(M_ARENA_MAX, kArenas);
  if (mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes) == 0) mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's cap
  // Above the stretch: freed, it stays. Both fit mallopt's int (at most 1.25 GiB).
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(stretch + kKeptFreeBytes));
  mallopt(M_TOP_PAD, static_cast<int>(stretch));
  if (void* block = std::malloc(kFirstBlockBytes)) {
    // The block and the padding after it, up to the new end of the heap, are untouched.
    const auto* heap_end = static_cast<const char*>(::sbrk(0));
    timing::advise_huge_pages(block, static_cast<size_t>(heap_end - static_cast<const char*>(block)));
    std::free(block);
  }
  mallopt(M_TOP_PAD, kDefaultTopPadBytes);
}

}  // namespace kerf::cli
