#include "phongdiff/scene/SceneLoader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "JsonNode.hpp"
#include "JsonText.hpp"
#include "MeshSpec.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/Bounds.hpp"
#include "phongdiff/scene/Framing.hpp"
#include "phongdiff/scene/Limits.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "phongdiff/scene/TextEncoding.hpp"
#include "phongdiff/scene/VertexNormals.hpp"

namespace phongdiff::scene {

// Defined in the file that CMake generates from data/scenes/default.json.
extern const char* const kDefaultSceneJson;

namespace {

using detail::JsonNode;

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

constexpr const char* kCoefficientReason =
    "the result is clamped to 1; larger only overflows float";

Material readMaterial(const JsonNode& node) {
  node.expectObject({"ka", "kd", "ks", "n"});
  Material m;
  m.ka = node.at("ka").scalarOrTriple(0.0, limits::kMaxCoefficient, kCoefficientReason);
  m.kd = node.at("kd").scalarOrTriple(0.0, limits::kMaxCoefficient, kCoefficientReason);
  m.ks = node.at("ks").scalarOrTriple(0.0, limits::kMaxCoefficient, kCoefficientReason);
  const JsonNode n = node.at("n");
  m.n = n.numberInRange(0.0, limits::kMaxPhongExponent,
                        "a sharper highlight is below float's resolution");
  if (m.n > 0.0 && m.n < limits::kMinPhongExponent)
    n.fail("expected n = 0 or n >= " + fmt(limits::kMinPhongExponent) +
           " (a smaller n is 0 in float but not in double), got " + fmt(m.n));
  return m;
}

Light readLight(const JsonNode& node) {
  node.expectObject({"position", "intensity", "attenuation"});
  Light l;
  l.position = node.at("position").coordinates();
  l.intensity = node.at("intensity").rgb01();
  if (const auto a = node.find("attenuation")) {
    const glm::dvec3 k =
        a->scalarOrTriple(0.0, limits::kMaxAttenuation, "each must be a normal float");
    if (!a->value().is_array()) a->fail("expected [kc, kl, kq]");
    if (k == glm::dvec3(0.0))
      a->fail("expected [kc, kl, kq] not all zero (the factor would be infinite)");
    for (int i = 0; i < 3; ++i)
      if (k[i] > 0.0 && k[i] < limits::kMinAttenuation)
        (*a)[static_cast<std::size_t>(i)].fail(
            "expected 0 or a number >= " + fmt(limits::kMinAttenuation) +
            " (each must be a normal float: GL flushes smaller ones to 0), got " + fmt(k[i]));
    l.attenuation = Attenuation{k.x, k.y, k.z};
  }
  return l;
}

ImageSpec readImage(const JsonNode& node) {
  node.expectObject({"width", "height", "background"});
  ImageSpec im;
  im.width = static_cast<int>(node.at("width").integer(1, limits::kMaxImageSide));
  im.height = static_cast<int>(node.at("height").integer(1, limits::kMaxImageSide));
  if (const auto b = node.find("background")) im.background = b->rgb01();
  return im;
}

// Vertices as the renderers get them (after the transform), within the coordinate limit;
// a fault is reported at the transform when there is one, else at the mesh.
void checkCoordinates(const Mesh& mesh, const JsonNode& place) {
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::dvec3& p = mesh.positions[i];
    for (int k = 0; k < 3; ++k)
      if (!(std::abs(p[k]) <= limits::kMaxCoordinate))
        place.fail("expected vertex coordinates within +-" + fmt(limits::kMaxCoordinate) +
                   " (float renderers square distances), vertex " + std::to_string(i) + " is at (" +
                   fmt(p.x) + ", " + fmt(p.y) + ", " + fmt(p.z) + ")" +
                   (place.place().ends_with("transform") ? " after the transform" : ""));
  }
}

// An object of `node` (its material, else `fallback`, and its transform) around `mesh`.
Object objectAround(const JsonNode& node, const JsonNode& meshNode, Mesh mesh,
                    const Material* fallback) {
  Object o;
  if (const auto m = node.find("material")) {
    o.material = readMaterial(*m);
  } else if (fallback != nullptr) {
    o.material = *fallback;
  } else {
    node.fail("missing key \"material\" (and no top-level \"material\" to default to)");
  }
  o.mesh = std::move(mesh);
  const auto t = node.find("transform");
  if (t) applyTransform(o.mesh, detail::readTransform(*t));
  checkCoordinates(o.mesh, t ? *t : meshNode);
  computeVertexNormals(o.mesh);
  return o;
}

Object readObject(const JsonNode& node, const JsonNode& meshNode, const Material* fallback,
                  const std::string& baseDir, ImportSummary& summary) {
  return objectAround(node, meshNode, detail::readMeshSpec(meshNode, baseDir, summary), fallback);
}

// The top-level "mesh": one object named after the scene, or, for a file of several parts
// (glTF), one object per part, named after it, each with the top-level material and
// transform.
void addTopLevelObjects(const JsonNode& root, const std::string& baseDir, Scene& scene) {
  const JsonNode meshNode = root.at("mesh");
  MeshFile read = detail::readMeshParts(meshNode, baseDir);
  scene.imported.add(read.summary);
  const bool named = read.parts.size() > 1;
  for (MeshPart& part : read.parts) {
    if (named && part.mesh.triangles.empty()) continue;  // points or lines only: not drawn
    Object object = objectAround(root, meshNode, std::move(part.mesh), nullptr);
    object.name = named ? part.name : scene.name;
    scene.objects.push_back(std::move(object));
  }
}

// A length the camera divides by or normalises: at least limits::kMinLength.
double lengthAtLeastMin(const JsonNode& node, double x, const char* what) {
  if (x < limits::kMinLength)
    node.fail(std::string("expected ") + what + " >= " + fmt(limits::kMinLength) +
              " (float renderers must carry it), got " + fmt(x));
  return x;
}

double largestComponent(glm::dvec3 v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// A positive length within the coordinate limit.
double positiveLength(const JsonNode& node) {
  const double x = node.numberAtLeast(0.0, false);
  if (x > limits::kMaxCoordinate)
    node.fail("expected a number <= " + fmt(limits::kMaxCoordinate) +
              " (float renderers must carry it), got " + fmt(x));
  return x;
}

// The half field of view's tangent, in the range the projection can carry in float.
void checkHalfFovTangent(const JsonNode& node, double tangent, const std::string& what) {
  if (tangent < limits::kMinHalfFovTangent || tangent > limits::kMaxHalfFovTangent)
    node.fail("expected " + what + " in [" + fmt(limits::kMinHalfFovTangent) + ", " +
              fmt(limits::kMaxHalfFovTangent) +
              "] (the projection's scale must stay a modest float), got " + fmt(tangent));
}

// near/far fitted to the scene's bounds (docs/scene.md), or as given.
NearFar nearFar(const JsonNode& node, glm::dvec3 eye, glm::dvec3 lookat, const Scene& scene);

// No "camera": the scene framed from the defaults' view, for the defaults' image size
// when there is one.
Camera framedCamera(const JsonNode& root, Scene& scene, const SceneDefaults& defaults) {
  const auto [w, h] = defaults.size.value_or(std::pair{scene.image.width, scene.image.height});
  const double aspect = static_cast<double>(w) / h;
  View view = defaults.view;
  if (view == View::Auto) {
    view = autoView(scene);
    if (view != View::Iso)
      scene.imported.note("seen nearly edge-on from iso (" +
                          fmt(100.0 * viewedAreaShare(scene, View::Iso)) +
                          "% of its area): framed from " + viewName(view));
  }
  const Framing f = frameSphere(boundingSphere(scene), view, aspect, root.file());
  const NearFar nf = nearFar(root, f.eye, f.lookat, scene);
  return fovyCamera(f.eye, f.lookat, f.up, kFramingFovyDeg,
                    static_cast<double>(scene.image.width) / scene.image.height, nf.near, nf.far);
}

// The camera needs the geometry (near/far are fitted to it), so it is read last.
Camera readCamera(const JsonNode& node, const Scene& scene) {
  node.expectObject({"eye", "lookat", "up", "focal", "sensor", "fovy_deg", "near", "far"});
  const glm::dvec3 eye = node.at("eye").coordinates();
  const glm::dvec3 lookat = node.at("lookat").coordinates();
  const glm::dvec3 up = node.at("up").coordinates();
  const glm::dvec3 dir = lookat - eye;
  if (dir == glm::dvec3(0.0)) node.at("lookat").fail("expected lookat different from eye");
  lengthAtLeastMin(node.at("lookat"), largestComponent(dir),
                   "the largest component of lookat - eye");
  if (up != glm::dvec3(0.0))
    lengthAtLeastMin(node.at("up"), largestComponent(up), "the largest component of up");
  if (up == glm::dvec3(0.0) ||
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
    checkHalfFovTangent(f, std::tan(glm::radians(fovyDeg) * 0.5), "tan(fovy_deg / 2)");
  } else {
    const JsonNode f = node.at("focal");
    focal = lengthAtLeastMin(f, positiveLength(f), "a focal length");
    const JsonNode s = node.at("sensor");
    sensor = s.vec2();
    for (std::size_t k = 0; k < 2; ++k) {
      const double size = sensor[static_cast<int>(k)];
      if (size <= 0.0) s[k].fail("expected a sensor size > 0");
      if (size > limits::kMaxCoordinate)
        s[k].fail("expected a sensor size <= " + fmt(limits::kMaxCoordinate) + ", got " +
                  fmt(size));
      lengthAtLeastMin(s[k], size, "a sensor size");
      checkHalfFovTangent(s[k], size / (2.0 * focal), "sensor / (2 focal)");
    }
  }

  const NearFar nf = nearFar(node, eye, lookat, scene);
  const double aspect = static_cast<double>(scene.image.width) / scene.image.height;
  return fovy ? fovyCamera(eye, lookat, up, fovyDeg, aspect, nf.near, nf.far)
              : seedCamera(eye, lookat, up, focal, sensor, nf.near, nf.far);
}

NearFar nearFar(const JsonNode& node, glm::dvec3 eye, glm::dvec3 lookat, const Scene& scene) {
  const BoundingSphere bounds = boundingSphere(scene);
  NearFar nf = fitNearFar(eye, lookat, bounds.centre, bounds.radius);
  const auto nearNode = node.find("near");
  const auto farNode = node.find("far");
  if (nearNode) nf.near = positiveLength(*nearNode);
  if (farNode) nf.far = positiveLength(*farNode);
  if (nf.far <= nf.near) {
    if (!nearNode && !farNode)
      node.fail("cannot fit near/far: the scene (radius " + fmt(bounds.radius) +
                ") is too small at its distance from the eye to separate them in double; give "
                "\"near\" and \"far\"");
    const std::string pair = "near " + std::to_string(nf.near) + ", far " + std::to_string(nf.far);
    if (farNode)
      farNode->fail("expected far > near (" + pair + (nearNode ? "" : ", near fitted") + ")");
    nearNode->fail("expected near < far (" + pair + ", far fitted to the scene; give \"far\")");
  }
  if (nf.near < limits::kMinLength) {
    if (nearNode) lengthAtLeastMin(*nearNode, nf.near, "near");
    node.fail("the fitted near " + fmt(nf.near) + " is below " + fmt(limits::kMinLength) +
              " (float renderers must carry it): the scene is too small; scale it up or give "
              "\"near\"");
  }
  if (nf.far / nf.near > limits::kMaxFarOverNear) {
    const std::string ratio = "far / near = " + fmt(nf.far) + " / " + fmt(nf.near);
    (farNode    ? *farNode
     : nearNode ? *nearNode
                : node)
        .fail("expected far / near <= " + fmt(limits::kMaxFarOverNear) +
              " (float depth cannot separate surfaces beyond), got " + ratio);
  }
  return nf;
}

// A model file as a scene document: one object, the default material, the image of the
// defaults (or 512 x 512); no camera, no lights: the loader frames it and adds the rig.
nlohmann::json modelDocument(const std::string& path, const SceneDefaults& defaults) {
  const Material m = defaultMaterial();
  const auto [w, h] = defaults.size.value_or(std::pair{512, 512});
  return {{"name", std::filesystem::path(path).stem().string()},
          {"mesh", {{"file", std::filesystem::path(path).filename().string()}}},
          {"material", {{"ka", m.ka.x}, {"kd", m.kd.x}, {"ks", m.ks.x}, {"n", m.n}}},
          {"image", {{"width", w}, {"height", h}, {"background", {0.1, 0.1, 0.12}}}}};
}

}  // namespace

Scene loadScene(const nlohmann::json& doc, const std::string& baseDir,
                const std::string& sourceName) {
  return loadScene(doc, baseDir, sourceName, SceneDefaults{});
}

Scene loadScene(const nlohmann::json& doc, const std::string& baseDir,
                const std::string& sourceName, const SceneDefaults& defaults) {
  detail::checkJsonDepth(doc, sourceName);
  const JsonNode root(doc, "", sourceName);
  root.expectObject({"name", "description", "mesh", "material", "transform", "objects", "camera",
                     "image", "ambient", "lights"});
  if (root.has("description")) root.at("description").string();  // free text, but a string
  Scene scene;
  scene.sourcePath = sourceName;
  scene.name = root.has("name") ? root.at("name").string()
                                : std::filesystem::path(sourceName).stem().string();
  scene.image = readImage(root.at("image"));
  const bool rig = !root.has("lights");  // the default rig, placed once the camera is
  scene.ambient =
      root.has("ambient") || !rig ? root.at("ambient").rgb01() : glm::dvec3(kDefaultAmbient);
  if (!rig) {
    const JsonNode lights = root.at("lights");
    if (lights.arraySize() > static_cast<std::size_t>(limits::kMaxLights))
      lights.fail("expected at most " + std::to_string(limits::kMaxLights) + " lights, got " +
                  std::to_string(lights.arraySize()) +
                  " (the GL reference carries them in one uniform block)");
    for (std::size_t i = 0; i < lights.arraySize(); ++i)
      scene.lights.push_back(readLight(lights[i]));
  }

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
      Object object =
          readObject(o, o.at("mesh"), fallback ? &*fallback : nullptr, baseDir, scene.imported);
      object.name = o.has("name") ? o.at("name").string() : "object" + std::to_string(i);
      scene.objects.push_back(std::move(object));
    }
  } else {
    if (!root.has("mesh")) root.fail("missing key \"mesh\" (or \"objects\")");
    addTopLevelObjects(root, baseDir, scene);
  }
  scene.camera = root.has("camera") ? readCamera(root.at("camera"), scene)
                                    : framedCamera(root, scene, defaults);
  if (rig) {
    const Framing placed{scene.camera.eye, scene.camera.lookat, scene.camera.up};
    scene.lights = defaultLights(boundingSphere(scene), placed);
  }
  return scene;
}

Scene loadScene(const std::string& path) {
  return loadScene(path, SceneDefaults{});
}

Scene loadScene(const std::string& path, const SceneDefaults& defaults) {
  const std::string baseDir = std::filesystem::path(path).parent_path().string();
  if (isMeshFile(path)) {
    Scene s = loadScene(modelDocument(path, defaults), baseDir, path, defaults);
    s.modelFile = path;
    return s;
  }
  const nlohmann::json doc = detail::parseSceneText(readText(path), path);
  return loadScene(doc, baseDir, path, defaults);
}

Scene defaultScene() {
  const std::string name = "default.json (built in)";
  return loadScene(detail::parseSceneText(kDefaultSceneJson, name), "", name);
}

}  // namespace phongdiff::scene
