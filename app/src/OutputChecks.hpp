#pragma once
// Checks of the files a command will write, made before any rendering: a run never
// fails at its end for an output it could have refused at its start.
#include <initializer_list>
#include <string>
#include <vector>

namespace phongdiff::app {

// Fail early (before any rendering) when an output file cannot be written: an
// extension not in the list, or a parent that is not a writable directory.
void checkOutputFile(const std::string& path, std::initializer_list<const char*> extensions);
inline void checkImageOutputPath(const std::string& path) {
  checkOutputFile(path, {".png", ".exr"});
}
// Refuses an output that would overwrite one of the inputs (same file, also through
// a link): the run would destroy what it reads.
void checkNotAnInput(const std::string& output, const std::vector<std::string>& inputs);

// checkNotAnInput for every file named `names` in the directory `dir`.
void checkNoneIsAnInput(const std::string& dir, const std::vector<std::string>& names,
                        const std::vector<std::string>& inputs);

}  // namespace phongdiff::app
