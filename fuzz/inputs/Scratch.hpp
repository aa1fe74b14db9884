#pragma once
// The fuzz targets' temp files: one directory per process, under $TMPDIR if set, else
// /dev/shm (memory, not disk), removed at exit.
#include <string>
#include <string_view>

namespace phongdiff::fuzz {

const std::string& scratchDir();

// Writes `bytes` to scratchDir()/name, replacing it, and returns the path.
std::string writeScratchFile(const std::string& name, std::string_view bytes);

}  // namespace phongdiff::fuzz
