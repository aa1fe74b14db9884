#pragma once
// The row of the independent GL timing program (bench/gl_frame_timer.cpp): run as a
// program of its own with LP_NUM_THREADS set; it prints one JSON object with its frame
// times. Its peak memory is the child's ru_maxrss.
#include <string>

#include "phongdiff/perf/BenchMatrix.hpp"
#include "phongdiff/perf/RowProcess.hpp"
#include "phongdiff/perf/RowResult.hpp"

namespace phongdiff::perf {

// `sceneFile`: a scene file or "default"; drawn at `width` x `height`.
RowResult runExternalTimer(const std::string& program, const std::string& sceneFile, int width,
                           int height, const RowSpec& row, const RowContext& ctx);

}  // namespace phongdiff::perf
