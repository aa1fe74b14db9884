#include "phongdiff/scene/MeshImport.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <tuple>
#include <vector>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/scene/TextEncoding.hpp"

namespace phongdiff::scene {

namespace {

// Closes the descriptor on every path out of readTextFile.
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

std::string errnoText(int error) {
  return std::strerror(error);
}

}  // namespace

std::string readTextFile(const std::string& path) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below anyway.
  const FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
  if (fd.get() < 0) throw core::InputError(path, "", "cannot read: " + errnoText(errno));
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0)
    throw core::InputError(path, "", "cannot read: " + errnoText(errno));
  // A directory, FIFO or device (/dev/zero) has no size to check and may never end.
  if (!S_ISREG(st.st_mode)) throw core::InputError(path, "", "cannot read: not a regular file");
  const auto size = static_cast<std::uint64_t>(st.st_size);
  core::MemoryBudget::require(size, "reading the file", path);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  // One read of the whole file: the readers then work on memory. A file that shrinks
  // meanwhile is read as far as it goes; one that grows is read up to its size at open.
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd.get(), bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw core::InputError(path, "", "cannot read: " + errnoText(errno));
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  bytes.resize(got);
  return bytes;
}

void mergeIdenticalPositions(Mesh& mesh) {
  std::map<std::tuple<double, double, double>, unsigned> byPosition;
  std::vector<unsigned> remap(mesh.positions.size());
  std::size_t kept = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::dvec3 p = mesh.positions[v];
    const auto [it, inserted] =
        byPosition.try_emplace({p.x, p.y, p.z}, static_cast<unsigned>(kept));
    remap[v] = it->second;
    if (inserted) mesh.positions[kept++] = p;
  }
  mesh.positions.resize(kept);
  for (glm::uvec3& t : mesh.triangles) t = glm::uvec3(remap[t.x], remap[t.y], remap[t.z]);
}

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// The one part of a format without parts: named after the file.
MeshFile onePart(const std::string& path, Mesh mesh, ImportSummary summary) {
  MeshFile file;
  file.parts.push_back({std::filesystem::path(path).stem().string(), std::move(mesh)});
  file.summary = std::move(summary);
  return file;
}

}  // namespace

bool isMeshFile(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl" || ext == ".gltf" ||
         ext == ".glb";
}

MeshFile readMeshFile(const std::string& path) {
  const std::string ext = lowerExtension(path);
  ImportSummary summary;
  MeshFile file;
  if (ext == ".obj") {
    Mesh mesh = parseObj(readText(path), path, summary);
    file = onePart(path, std::move(mesh), std::move(summary));
  } else if (ext == ".off") {
    Mesh mesh = parseOff(readText(path), path, summary);
    file = onePart(path, std::move(mesh), std::move(summary));
  } else if (ext == ".ply" || ext == ".stl") {
    Mesh mesh = importWithAssimp(path, summary);
    file = onePart(path, std::move(mesh), std::move(summary));
  } else if (ext == ".gltf" || ext == ".glb") {
    file = importGltf(path);
  } else {
    throw core::InputError(
        path, "",
        "unknown mesh format '" + ext + "' (expected .obj, .off, .ply, .stl, .gltf or .glb)");
  }
  std::size_t triangles = 0;
  for (const MeshPart& part : file.parts) triangles += part.mesh.triangles.size();
  if (triangles == 0)
    throw core::InputError(path, "", "expected at least one triangle, found none");
  return file;
}

Mesh importMesh(const std::string& path) {
  return joinParts(readMeshFile(path));
}

Mesh joinParts(MeshFile file) {
  if (file.parts.size() == 1) return std::move(file.parts.front().mesh);
  Mesh all;
  bool anyColor = false;
  for (const MeshPart& part : file.parts) anyColor = anyColor || !part.mesh.colors.empty();
  for (const MeshPart& part : file.parts) {
    const auto first = static_cast<unsigned>(all.positions.size());
    all.positions.insert(all.positions.end(), part.mesh.positions.begin(),
                         part.mesh.positions.end());
    if (anyColor) {
      if (part.mesh.colors.empty())
        all.colors.resize(all.positions.size(), glm::dvec3(1.0));
      else
        all.colors.insert(all.colors.end(), part.mesh.colors.begin(), part.mesh.colors.end());
    }
    for (const glm::uvec3 t : part.mesh.triangles) all.triangles.push_back(t + first);
  }
  return all;
}

}  // namespace phongdiff::scene
