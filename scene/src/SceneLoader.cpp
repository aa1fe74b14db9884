#include "phongdiff/scene/SceneLoader.hpp"

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "JsonNode.hpp"
#include "MeshSpec.hpp"
#include "phongdiff/scene/Bounds.hpp"
#include "phongdiff/scene/InputError.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "phongdiff/scene/VertexNormals.hpp"

namespace phongdiff::scene {

// Defined in the file that CMake generates from data/scenes/default.json.
extern const char* const kDefaultSceneJson;

namespace {

using detail::JsonNode;

constexpr long long kMaxImageSide = 16384;

Material readMaterial(const JsonNode& node) {
  node.expectObject({"ka", "kd", "ks", "n"});
  Material m;
  m.ka = node.at("ka").scalarOrTriple(0.0);
  m.kd = node.at("kd").scalarOrTriple(0.0);
  m.ks = node.at("ks").scalarOrTriple(0.0);
  m.n = node.at("n").numberAtLeast(0.0, true);
  return m;
}

Light readLight(const JsonNode& node) {
  node.expectObject({"position", "intensity", "attenuation"});
  Light l;
  l.position = node.at("position").vec3();
  l.intensity = node.at("intensity").rgb01();
  if (const auto a = node.find("attenuation")) {
    const glm::dvec3 k = a->scalarOrTriple(0.0);
    if (!a->value().is_array()) a->fail("expected [kc, kl, kq]");
    if (k == glm::dvec3(0.0))
      a->fail("expected [kc, kl, kq] not all zero (the factor would be infinite)");
    l.attenuation = Attenuation{k.x, k.y, k.z};
  }
  return l;
}

ImageSpec readImage(const JsonNode& node) {
  node.expectObject({"width", "height", "background"});
  ImageSpec im;
  im.width = static_cast<int>(node.at("width").integer(1, kMaxImageSide));
  im.height = static_cast<int>(node.at("height").integer(1, kMaxImageSide));
  if (const auto b = node.find("background")) im.background = b->rgb01();
  return im;
}

Object readObject(const JsonNode& node, const JsonNode& meshNode, const Material* fallback,
                  const std::string& baseDir) {
  Object o;
  if (const auto m = node.find("material")) {
    o.material = readMaterial(*m);
  } else if (fallback != nullptr) {
    o.material = *fallback;
  } else {
    node.fail("missing key \"material\" (and no top-level \"material\" to default to)");
  }
  o.mesh = detail::readMeshSpec(meshNode, baseDir);
  if (const auto t = node.find("transform")) applyTransform(o.mesh, detail::readTransform(*t));
  computeVertexNormals(o.mesh);
  return o;
}

// The camera needs the geometry (near/far are fitted to it), so it is read last.
Camera readCamera(const JsonNode& node, const Scene& scene) {
  node.expectObject({"eye", "lookat", "up", "focal", "sensor", "fovy_deg", "near", "far"});
  const glm::dvec3 eye = node.at("eye").vec3();
  const glm::dvec3 lookat = node.at("lookat").vec3();
  const glm::dvec3 up = node.at("up").vec3();
  const glm::dvec3 dir = lookat - eye;
  if (glm::length(dir) == 0.0) node.at("lookat").fail("expected lookat different from eye");
  if (glm::length(up) == 0.0 ||
      glm::length(glm::cross(glm::normalize(dir), glm::normalize(up))) < 1e-9)
    node.at("up").fail("expected up not parallel to the view direction lookat - eye");

  const bool fovy = node.has("fovy_deg");
  if (fovy && (node.has("focal") || node.has("sensor")))
    node.at("fovy_deg").fail("expected either \"fovy_deg\" or \"focal\" + \"sensor\", not both");
  double fovyDeg = 0.0, focal = 0.0;
  glm::dvec2 sensor(0.0);
  if (fovy) {
    const JsonNode f = node.at("fovy_deg");
    fovyDeg = f.number();
    if (fovyDeg <= 0.0 || fovyDeg >= 180.0) f.fail("expected a field of view in (0, 180) degrees");
  } else {
    focal = node.at("focal").numberAtLeast(0.0, false);
    const JsonNode s = node.at("sensor");
    sensor = s.vec2();
    for (std::size_t k = 0; k < 2; ++k)
      if (sensor[static_cast<int>(k)] <= 0.0) s[k].fail("expected a sensor size > 0");
  }

  const BoundingSphere bounds = boundingSphere(scene);
  NearFar nf = fitNearFar(eye, lookat, bounds.centre, bounds.radius);
  const auto nearNode = node.find("near");
  const auto farNode = node.find("far");
  if (nearNode) nf.near = nearNode->numberAtLeast(0.0, false);
  if (farNode) nf.far = farNode->numberAtLeast(0.0, false);
  if (nf.far <= nf.near) {
    if (!nearNode && !farNode)
      node.fail("cannot fit near/far to a scene of zero extent; give \"near\" and \"far\"");
    const std::string pair = "near " + std::to_string(nf.near) + ", far " + std::to_string(nf.far);
    if (farNode)
      farNode->fail("expected far > near (" + pair + (nearNode ? "" : ", near fitted") + ")");
    nearNode->fail("expected near < far (" + pair + ", far fitted to the scene; give \"far\")");
  }
  const double aspect = static_cast<double>(scene.image.width) / scene.image.height;
  return fovy ? fovyCamera(eye, lookat, up, fovyDeg, aspect, nf.near, nf.far)
              : seedCamera(eye, lookat, up, focal, sensor, nf.near, nf.far);
}

}  // namespace

Scene loadScene(const nlohmann::json& doc, const std::string& baseDir,
                const std::string& sourceName) {
  const JsonNode root(doc, "", sourceName);
  root.expectObject({"name", "description", "mesh", "material", "transform", "objects", "camera",
                     "image", "ambient", "lights"});
  if (root.has("description")) root.at("description").string();  // free text, but a string
  Scene scene;
  scene.sourcePath = sourceName;
  scene.name = root.has("name") ? root.at("name").string()
                                : std::filesystem::path(sourceName).stem().string();
  scene.image = readImage(root.at("image"));
  scene.ambient = root.at("ambient").rgb01();
  const JsonNode lights = root.at("lights");
  for (std::size_t i = 0; i < lights.arraySize(); ++i) scene.lights.push_back(readLight(lights[i]));

  if (root.has("objects")) {
    if (root.has("mesh")) root.at("mesh").fail("expected either \"mesh\" or \"objects\", not both");
    if (root.has("transform"))
      root.at("transform")
          .fail("expected \"transform\" inside each object when \"objects\" is used");
    std::optional<Material> fallback;
    if (root.has("material")) fallback = readMaterial(root.at("material"));
    const JsonNode objects = root.at("objects");
    if (objects.arraySize() == 0) objects.fail("expected at least one object");
    for (std::size_t i = 0; i < objects.arraySize(); ++i) {
      const JsonNode o = objects[i];
      o.expectObject({"name", "mesh", "material", "transform"});
      Object object = readObject(o, o.at("mesh"), fallback ? &*fallback : nullptr, baseDir);
      object.name = o.has("name") ? o.at("name").string() : "object" + std::to_string(i);
      scene.objects.push_back(std::move(object));
    }
  } else {
    if (!root.has("mesh")) root.fail("missing key \"mesh\" (or \"objects\")");
    Object object = readObject(root, root.at("mesh"), nullptr, baseDir);
    object.name = scene.name;
    scene.objects.push_back(std::move(object));
  }
  scene.camera = readCamera(root.at("camera"), scene);
  return scene;
}

namespace {

// "line L, column C" of the byte at `offset` (0-based) of `text`.
std::string lineColumn(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

Scene loadScene(const std::string& path) {
  const std::string text = readTextFile(path);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann reports a 1-based byte offset; people want line and column.
    std::string detail = e.what();
    if (const std::size_t p = detail.find("syntax error"); p != std::string::npos)
      detail = detail.substr(p);
    throw InputError(path, lineColumn(text, e.byte == 0 ? 0 : e.byte - 1),
                     "malformed JSON (" + detail + ")");
  } catch (const nlohmann::json::exception& e) {
    // Number overflow ("1e400"): nlohmann names the token but not where it is.
    const std::string what = e.what();
    const std::size_t q = what.find('\'');
    const std::size_t q2 = q == std::string::npos ? q : what.find('\'', q + 1);
    std::string place;
    if (q2 != std::string::npos) {
      const std::size_t at = text.find(what.substr(q + 1, q2 - q - 1));
      if (at != std::string::npos) place = lineColumn(text, at);
    }
    throw InputError(path, place,
                     "expected a finite number (" + what.substr(what.find(']') + 2) + ")");
  }
  return loadScene(doc, std::filesystem::path(path).parent_path().string(), path);
}

Scene defaultScene() {
  return loadScene(nlohmann::json::parse(kDefaultSceneJson), "", "default.json (built in)");
}

}  // namespace phongdiff::scene
