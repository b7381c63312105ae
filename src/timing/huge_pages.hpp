// Transparent huge pages for a large buffer written once: a hint that lets it fault in 2 MiB
// at a time instead of 4 KiB, each fault dear on a virtual machine (docs/performance.md, End
// to end). Only the whole 2 MiB pages inside [begin, begin + bytes) are advised; the kernel
// may refuse (its setting, or no room), and then nothing changes but the faults. It neither
// allocates nor touches the memory.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>

namespace kerf::timing {

inline constexpr std::uintptr_t kHugePageBytes = std::uintptr_t{2} << 20;  // x86-64's

inline void advise_huge_pages(const void* begin, std::size_t bytes) {
  const auto b = reinterpret_cast<std::uintptr_t>(begin);
  const std::uintptr_t first = (b + kHugePageBytes - 1) & ~(kHugePageBytes - 1);
  const std::uintptr_t last = (b + bytes) & ~(kHugePageBytes - 1);
  if (last > first) ::madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);  // errors ignored
}

}  // namespace kerf::timing
