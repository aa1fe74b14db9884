#include "phongdiff/scene/PreparedFrame.hpp"

#include <limits>
#include <string>

#include "SceneFrame.hpp"
#include "phongdiff/core/InputError.hpp"

namespace phongdiff::scene {

namespace {

void checkMesh(const Scene& world, std::size_t o) {
  const Mesh& m = world.objects[o].mesh;
  const std::string place = "/objects/" + std::to_string(o) + "/mesh";
  const std::size_t nv = m.positions.size();
  auto perVertex = [&](std::size_t n, const char* what) {
    if (n != 0 && n != nv)
      throw core::InputError(world.sourcePath, place,
                             std::string("no ") + what + " or one per vertex (" +
                                 std::to_string(n) + " for " + std::to_string(nv) + " vertices)");
  };
  perVertex(m.normals.size(), "normals");
  perVertex(m.colors.size(), "colours");
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const glm::uvec3& i = m.triangles[t];
    if (i.x >= nv || i.y >= nv || i.z >= nv)
      throw core::InputError(world.sourcePath, place,
                             "triangle " + std::to_string(t) + ": indices within the " +
                                 std::to_string(nv) + " vertices");
  }
}

}  // namespace

PreparedFrame prepareFrame(const Scene& world, const RenderOptions& options) {
  PreparedFrame f;
  f.origin = frameOrigin(world, options.coordinates);
  f.shell = movedShell(world, f.origin);
  f.mvp = f.shell.camera.projection() * f.shell.camera.view();
  f.terms = options.terms;
  f.model = options.model;
  for (std::size_t o = 0; o < world.objects.size(); ++o) {
    checkMesh(world, o);
    f.firstPrimitive.push_back(static_cast<std::int32_t>(f.triangleCount));
    f.triangleCount += world.objects[o].mesh.triangles.size();
    if (f.triangleCount > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
      throw core::InputError(world.sourcePath, "/objects", "at most 2^31 - 1 triangles in all");
  }
  // The same order in either frame: painterOrder reads the world scene.
  if (options.visibility == Visibility::Painter) f.painterOrder = painterOrder(world);
  return f;
}

}  // namespace phongdiff::scene
