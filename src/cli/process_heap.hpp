// The heap a kerf command reads and plans in: glibc's malloc tuned for a few large vectors
// written once, and a first stretch of heap (1 GiB, or a quarter of the address-space limit
// when that is less) asked for transparent huge pages. Call
// prepare_heap() once at the start of a command that reads a drawing (kerf plan, kerf info,
// and the bench's in-process read, so that it times what those commands do).
//
// It does not limit memory (memory_limit.hpp does), allocate anything that stays, or fail:
// a kernel that refuses huge pages, or a limit that refuses the growth, leaves the heap as
// glibc's defaults make it.
#pragma once

namespace kerf::cli {

void prepare_heap();

}  // namespace kerf::cli
