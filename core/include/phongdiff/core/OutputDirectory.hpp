#pragma once
// The outputs of one run (check's images, heatmaps and metrics), published as one set:
// they are written into a fresh staging directory beside the target, which then takes
// the target's place in one atomic rename (an exchange when the target exists). A
// reader of the target sees the whole previous set or the whole new one, never a mix
// of two runs or a run cut short; an interrupted run (error, SIGINT, SIGTERM) leaves
// the target as it was and removes its staging directory.
#include <functional>
#include <string>
#include <vector>

namespace phongdiff::core {

class OutputDirectory {
 public:
  // `target` must be absent, an empty directory, or an earlier output directory of
  // phongdiff (it holds kMarker, or only names from `ownNames`): anything else is a
  // user's directory and is refused (InputError) rather than replaced. Creates the
  // parent directories and the staging directory; removes staging directories left
  // by killed runs.
  OutputDirectory(const std::string& target, const std::vector<std::string>& ownNames);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  // Where to write output `name` (a plain file name) before commit().
  std::string file(const std::string& name) const;
  // Calls writer(file(name)); a failure's message names the output as the user knows
  // it (inside the target), not the staging directory.
  void write(const std::string& name, const std::function<void(const std::string&)>& writer) const;
  // Publishes the staged set as the target. Throws InputError when it cannot.
  void commit();

  static constexpr const char* kMarker = ".phongdiff-output";

 private:
  std::string target_;
  std::string staging_;
  bool committed_ = false;
};

}  // namespace phongdiff::core
