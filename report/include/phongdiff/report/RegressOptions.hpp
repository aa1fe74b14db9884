#pragma once
// What `phongdiff regress` was asked to do (docs/regress.md).
#include <optional>
#include <string>

#include "phongdiff/report/Goldens.hpp"
#include "phongdiff/report/Shard.hpp"

namespace phongdiff::report {

struct RegressOptions {
  std::string suite;  // the suite file
  std::string out;    // the output directory, replaced as a whole
  GoldenUpdate update = GoldenUpdate::None;
  std::optional<Shard> shard;
  std::string caseName;               // run only this case ("" for all)
  std::string version;                // phongdiff's version, recorded with new goldens
  std::string program = "phongdiff";  // how the update commands name the program
};

}  // namespace phongdiff::report
