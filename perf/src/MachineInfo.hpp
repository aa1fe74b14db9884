#pragma once
// The machine a bench ran on, recorded with its figures: CPU, the ISA this build was
// compiled for, hardware threads, kernel; the GL driver and Mesa version come from the
// llvmpipe row's description.
#include <nlohmann/json.hpp>

namespace phongdiff::perf {

// {cpu, hardware_threads, isa, kernel, compiler}
nlohmann::json machineInfo();

}  // namespace phongdiff::perf
