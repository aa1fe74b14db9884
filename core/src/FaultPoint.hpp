#pragma once
// A hook for the fault-injection tests at each named step of writing outputs, so that a
// test can interrupt a write at an exact point instead of timing a kill. Inert unless
// the environment variable PHONGDIFF_FAULT is set to ACTION@POINT:
//   POINT  write:NAME    a temporary file for output NAME was created, nothing written yet
//          rename:NAME   its contents are complete, it is about to replace NAME
//          commit:NAME   the staging directory for output directory NAME is complete
//          replace:NAME  NAME was replaced, the previous contents are not yet removed
//   ACTION fail          the step fails as a full disk would (ENOSPC)
//          pause         write this process's pid to the file named by PHONGDIFF_FAULT_READY
//                        and wait there (for the test's signal)
//          kill          die at once of SIGKILL (nothing can clean up)
// NAME is a file or directory name without its folder. Not for users: docs/reliability.md.
#include <string>

namespace phongdiff::core {

// `path` is the output concerned (for the failure message).
void faultPoint(const char* step, const std::string& path);

}  // namespace phongdiff::core
