#include "phongdiff/scene/MeshImport.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "phongdiff/scene/InputError.hpp"

namespace phongdiff::scene {

std::string readTextFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "",
                     std::filesystem::exists(path, ec) ? "cannot read: not a regular file"
                                                       : "cannot read: no such file");
  // One fread of the whole file: the mesh readers then work on memory.
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(path, "", "cannot open for reading");
  std::string text;
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, f.get())) > 0) text.append(buffer, got);
  if (std::ferror(f.get())) throw InputError(path, "", "read error");
  return text;
}

Mesh importMesh(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  Mesh mesh;
  if (ext == ".obj") {
    mesh = parseObj(readTextFile(path), path);
  } else if (ext == ".off") {
    mesh = parseOff(readTextFile(path), path);
  } else if (ext == ".ply" || ext == ".stl") {
    mesh = importWithAssimp(path);
  } else {
    throw InputError(path, "",
                     "unknown mesh format '" + ext + "' (expected .obj, .off, .ply or .stl)");
  }
  if (mesh.triangles.empty())
    throw InputError(path, "", "expected at least one triangle, found none");
  return mesh;
}

}  // namespace phongdiff::scene
