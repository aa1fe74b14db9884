#include "Promises.hpp"

#include <cmath>

#include "FuzzInputs.hpp"

namespace phongdiff::fuzz {

namespace {

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

[[noreturn]] void broken(const std::string& where, const std::string& what) {
  throw BrokenPromise(where + ": accepted, but " + what);
}

}  // namespace

void checkMesh(const scene::Mesh& mesh, const std::string& where, bool withNormals) {
  const std::size_t n = mesh.positions.size();
  if (mesh.triangles.empty()) broken(where, "the mesh has no triangles");
  for (const glm::uvec3& t : mesh.triangles)
    if (t.x >= n || t.y >= n || t.z >= n) broken(where, "a triangle index is out of range");
  if (!mesh.colors.empty() && mesh.colors.size() != n)
    broken(where, "the colours do not match the positions");
  for (const glm::dvec3& p : mesh.positions)
    if (!finite(p)) broken(where, "a position is not finite");
  for (const glm::dvec3& c : mesh.colors)
    if (!finite(c) || glm::any(glm::lessThan(c, glm::dvec3(0.0))) ||
        glm::any(glm::greaterThan(c, glm::dvec3(1.0))))
      broken(where, "a colour is outside [0, 1]");
  if (!withNormals) return;
  if (mesh.normals.size() != n) broken(where, "the normals do not match the positions");
  // Zero where no triangle with an area touches the vertex, otherwise unit.
  for (const glm::dvec3& v : mesh.normals)
    if (!finite(v) || (v != glm::dvec3(0.0) && std::abs(glm::length(v) - 1.0) > 1e-6))
      broken(where, "a normal is neither unit nor zero");
}

void checkScene(const scene::Scene& scene) {
  if (scene.objects.empty()) broken(scene.sourcePath, "the scene has no objects");
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    checkMesh(scene.objects[i].mesh, scene.sourcePath + ": object " + std::to_string(i), true);
  const scene::Camera& c = scene.camera;
  if (!finite(c.eye) || !finite(c.lookat) || !finite(c.up))
    broken(scene.sourcePath, "the camera is not finite");
  const bool frustum = c.left < c.right && c.bottom < c.top && c.near > 0.0 && c.far > c.near &&
                       std::isfinite(c.left) && std::isfinite(c.right) && std::isfinite(c.bottom) &&
                       std::isfinite(c.top) && std::isfinite(c.far);
  if (!frustum) broken(scene.sourcePath, "the frustum is empty or not finite");
}

void checkImage(const core::Image& image, const std::string& where, bool unitRange) {
  if (image.width <= 0 || image.height <= 0) broken(where, "the image is empty");
  if (image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    broken(where, "rgba does not have 4 floats per pixel");
  // Read ids (an EXR's phongdiff.triangle) are what a renderer writes: one per pixel, >= -1.
  if (!image.primitive.empty() &&
      image.primitive.size() != static_cast<std::size_t>(image.width) * image.height)
    broken(where, "the triangle ids are neither absent nor one per pixel");
  for (const std::int32_t id : image.primitive)
    if (id < -1) broken(where, "a triangle id is below -1 (background)");
  if (!unitRange) return;
  for (const float v : image.rgba)
    if (!(v >= 0.0f && v <= 1.0f)) broken(where, "a pixel is outside [0, 1]");
}

}  // namespace phongdiff::fuzz
