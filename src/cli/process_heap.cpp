#include "cli/process_heap.hpp"

#include <malloc.h>
#include <unistd.h>

#include <cstddef>
#include <cstdlib>

#include "timing/huge_pages.hpp"

namespace kerf::cli {
namespace {

// glibc's malloc maps every block over 128 KiB (up to 32 MiB as it adapts) afresh and
// returns freed heap over 128 KiB to the kernel, so a plan's large vectors fault their pages
// in again and again; and every page is faulted in 4 KiB at a time, dear on a virtual
// machine. So: blocks up to 64 MiB come from the heap, up to 256 MiB of freed heap is kept
// for reuse, and the heap is grown once by kHugeHeapBytes, untouched, and that stretch asked
// for transparent huge pages (2 MiB). Gear at 10^5 vertices, default outputs: 40 k minor
// faults -> 24 k (thresholds) -> 1.8 k (huge pages), CPU 1.43 -> 0.84 s (fastest of 3), peak
// +10 MB; the 10^5 sheet DXF read 0.53 -> 0.31 s CPU (docs/performance.md, End to end and
// Reading).
constexpr int kMmapThresholdBytes = 64 << 20;
constexpr int kTrimThresholdBytes = 256 << 20;
constexpr int kHugeHeapBytes = 160 << 20;              // below the trim threshold: freed, it stays
constexpr size_t kFirstBlockBytes = size_t{32} << 20;  // below the mmap threshold: from the heap
constexpr int kDefaultTopPadBytes = 128 << 10;         // glibc's (mallopt(3))
// One arena for every thread: kerf plan renders a file's outputs on several threads, and
// each further arena is mapped afresh in 4 KiB pages, outside the huge-page stretch. Wavy at
// 10^5 vertices, default outputs, two threads: 8.8 k minor faults -> 1.9 k, CPU 0.79 ->
// 0.72 s, peak 129 -> 110 MB, wall 0.55 -> 0.52 s (fastest of 3, idle machine); the
// threads' few large allocations do not contend for the one lock.
constexpr int kArenas = 1;

}  // namespace

void prepare_heap() {
  mallopt(M_ARENA_MAX, kArenas);
  if (mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes) == 0) mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's cap
  mallopt(M_TRIM_THRESHOLD, kTrimThresholdBytes);
  mallopt(M_TOP_PAD, kHugeHeapBytes);
  if (void* block = std::malloc(kFirstBlockBytes)) {
    // The block and the padding after it, up to the new end of the heap, are untouched.
    const auto* heap_end = static_cast<const char*>(::sbrk(0));
    timing::advise_huge_pages(block, static_cast<size_t>(heap_end - static_cast<const char*>(block)));
    std::free(block);
  }
  mallopt(M_TOP_PAD, kDefaultTopPadBytes);
}

}  // namespace kerf::cli
