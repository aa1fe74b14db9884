#pragma once
// The scene model every renderer reads. All geometry is in world space and in
// double precision; a renderer converts to its own arithmetic once, in prepare().
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "phongdiff/scene/Camera.hpp"
#include "phongdiff/scene/ImportSummary.hpp"

namespace phongdiff::scene {

struct Material {
  glm::dvec3 ka{0.1};
  glm::dvec3 kd{0.8};
  glm::dvec3 ks{1.0};
  double n = 1.0;  // Phong exponent, >= 0
};

// Factor 1 / (kc + kl d + kq d^2); absent on a light means no attenuation.
struct Attenuation {
  double kc = 1.0;
  double kl = 0.0;
  double kq = 0.0;
};

struct Light {
  glm::dvec3 position{0.0};
  glm::dvec3 intensity{1.0};  // RGB in [0, 1]
  std::optional<Attenuation> attenuation;
};

struct Mesh {
  std::vector<glm::dvec3> positions;  // world space
  std::vector<glm::dvec3> colors;     // one per position, or empty: white
  std::vector<glm::uvec3> triangles;  // indices into positions
  std::vector<glm::dvec3> normals;    // one unit normal per position (VertexNormals.hpp)
};

struct Object {
  std::string name;
  Mesh mesh;
  Material material;
};

struct ImageSpec {
  int width = 512;
  int height = 512;
  glm::dvec3 background{1.0};
};

struct Scene {
  std::string name;
  std::string sourcePath;  // the scene file, for messages
  std::vector<Object> objects;
  Camera camera;
  ImageSpec image;
  glm::dvec3 ambient{0.0};  // Ia
  std::vector<Light> lights;
  // What the mesh files held that is not drawn as it stands, added up over the scene.
  ImportSummary imported;
  // The model file when the scene was built around one (a model file given as the scene),
  // relative to the working directory; empty for a scene file.
  std::string modelFile;

  std::size_t triangleCount() const {
    std::size_t n = 0;
    for (const auto& o : objects) n += o.mesh.triangles.size();
    return n;
  }
};

}  // namespace phongdiff::scene
