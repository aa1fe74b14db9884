#pragma once
// Large buffers asked for with 2 MiB pages where the kernel leaves it to the program
// (transparent huge pages in "madvise" mode). A 4096x4096 float RGBA image is 65536 4-KiB
// page faults otherwise, which on a virtual machine cost more than the comparison itself
// (docs/compare-speed.md).
#include <sys/mman.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <vector>

#include "phongdiff/core/ParallelBands.hpp"

namespace phongdiff::compare {

// A hint only: where it is refused, the pages are the usual ones and nothing else changes.
inline void adviseHugePages(void* data, std::size_t bytes) {
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const auto start = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (start + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (start + bytes) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

// The pages of a large buffer faulted in by all cores at once (MADV_POPULATE_WRITE, Linux
// 5.14): the kernel clears each page it hands out, and for a 256 MB image on a virtual
// machine that clearing is a second of CPU time, which one thread would spend alone.
// Also a hint only: where the call is refused, the pages are faulted in on first touch.
inline void populateInParallel(void* data, std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  constexpr std::size_t kWorthIt = std::size_t{32} << 20;
#ifdef MADV_POPULATE_WRITE
  const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
  if (bytes < kWorthIt || threads < 2) return;
  const auto start = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = (start + kHuge - 1) & ~std::uintptr_t{kHuge - 1};
  const std::uintptr_t end = (start + bytes) & ~std::uintptr_t{kHuge - 1};
  const std::size_t pages = (end - begin) / kHuge;
  const auto piece = [&](unsigned t) {
    const std::uintptr_t from = begin + pages * t / threads * kHuge;
    const std::uintptr_t to = begin + pages * (t + 1) / threads * kHuge;
    if (to > from) ::madvise(reinterpret_cast<void*>(from), to - from, MADV_POPULATE_WRITE);
  };
  core::forEachBand(static_cast<int>(threads), [&](int t) { piece(static_cast<unsigned>(t)); });
#else
  (void)data, (void)bytes, (void)kHuge, (void)kWorthIt;
#endif
}

// v.resize(n) with the memory advised and faulted in before it is first touched (reserve
// touches nothing; the faults are the kernel's, not an access to the vector's elements).
template <class T>
void resizeWithHugePages(std::vector<T>& v, std::size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), n * sizeof(T));
  if (v.empty()) populateInParallel(v.data(), n * sizeof(T));
  v.resize(n);
}

}  // namespace phongdiff::compare
