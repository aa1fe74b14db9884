#pragma once
// Peak resident memory of this process (VmHWM of /proc/self/status).
#include <cstdint>

namespace phongdiff::perf {

// Bytes; 0 where /proc is not there.
std::uint64_t peakResidentBytes();

}  // namespace phongdiff::perf
