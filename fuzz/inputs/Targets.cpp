#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "FuzzInputs.hpp"
#include "Scratch.hpp"
#include "phongdiff/core/MemoryBudget.hpp"

namespace phongdiff::fuzz {

void setUpFuzzing() {
  core::MemoryBudget::setLimit(kFuzzMemoryBudget);
  // Scenes in the corpus name these mesh files; they sit beside scene.json.
  const std::filesystem::path meshes = PHONGDIFF_FUZZ_SCENE_MESHES;
  std::error_code ec;
  if (!std::filesystem::is_directory(meshes, ec))
    throw std::runtime_error("the scene target's meshes are missing: " + meshes.string());
  for (const auto& entry : std::filesystem::directory_iterator(meshes)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    writeScratchFile(entry.path().filename().string(), bytes.str());
  }
}

const std::vector<Target>& allTargets() {
  static const std::vector<Target> targets = {
      {"scene_loader", &sceneLoaderInput}, {"obj_reader", &objReaderInput},
      {"off_reader", &offReaderInput},     {"mesh_import", &meshImportInput},
      {"png_reader", &pngReaderInput},     {"exr_reader", &exrReaderInput},
  };
  return targets;
}

}  // namespace phongdiff::fuzz
