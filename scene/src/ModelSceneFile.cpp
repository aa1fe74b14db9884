#include "phongdiff/scene/ModelSceneFile.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "phongdiff/scene/Framing.hpp"

namespace phongdiff::scene {

namespace {

nlohmann::json triple(glm::dvec3 v) {
  return {v.x, v.y, v.z};
}

}  // namespace

std::string modelSceneFileText(const Scene& scene, const std::string& outPath) {
  if (scene.modelFile.empty() || scene.objects.empty())
    throw std::logic_error("modelSceneFileText: the scene was not built around a model file");
  namespace fs = std::filesystem;
  const fs::path folder = fs::absolute(outPath).parent_path();
  const fs::path mesh = fs::absolute(scene.modelFile).lexically_relative(folder);
  const Material& m = scene.objects.front().material;
  nlohmann::json lights = nlohmann::json::array();
  for (const Light& l : scene.lights)
    lights.push_back({{"position", triple(l.position)}, {"intensity", triple(l.intensity)}});
  const nlohmann::json doc = {
      {"name", scene.name},
      {"mesh", {{"file", mesh.generic_string()}}},
      {"material", {{"ka", triple(m.ka)}, {"kd", triple(m.kd)}, {"ks", triple(m.ks)}, {"n", m.n}}},
      {"camera",
       {{"eye", triple(scene.camera.eye)},
        {"lookat", triple(scene.camera.lookat)},
        {"up", triple(scene.camera.up)},
        {"fovy_deg", kFramingFovyDeg}}},
      {"image",
       {{"width", scene.image.width},
        {"height", scene.image.height},
        {"background", triple(scene.image.background)}}},
      {"ambient", triple(scene.ambient)},
      {"lights", lights}};
  return doc.dump(2) + "\n";
}

}  // namespace phongdiff::scene
