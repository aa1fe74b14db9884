#include "MeshSpec.hpp"

#include <filesystem>

#include "phongdiff/scene/MeshImport.hpp"
#include "phongdiff/scene/Primitives.hpp"

namespace phongdiff::scene::detail {

namespace {

// Limits keep a typo from asking for gigabytes.
constexpr long long kMaxSteps = 1024;

int intParam(const JsonNode& node, const char* key, int fallback, long long lo, long long hi) {
  const auto v = node.find(key);
  return v ? static_cast<int>(v->integer(lo, hi)) : fallback;
}

double positiveParam(const JsonNode& node, const char* key, double fallback) {
  const auto v = node.find(key);
  return v ? v->numberAtLeast(0.0, false) : fallback;
}

Mesh primitive(const JsonNode& node) {
  const JsonNode nameNode = node.at("primitive");
  const std::string name = nameNode.string();
  if (name == "uv_sphere") {
    node.expectObject({"primitive", "rings", "segments", "radius", "color"});
    return uvSphere(intParam(node, "rings", 16, 2, kMaxSteps),
                    intParam(node, "segments", 32, 3, kMaxSteps),
                    positiveParam(node, "radius", 1.0));
  }
  if (name == "icosphere") {
    node.expectObject({"primitive", "subdivisions", "radius", "color"});
    return icosphere(intParam(node, "subdivisions", 2, 0, 8), positiveParam(node, "radius", 1.0));
  }
  if (name == "torus") {
    node.expectObject({"primitive", "major_radius", "minor_radius", "rings", "segments", "color"});
    const double major = positiveParam(node, "major_radius", 1.0);
    const double minor = positiveParam(node, "minor_radius", 0.25 * major);
    if (minor >= major)
      (node.has("minor_radius") ? node.at("minor_radius") : node.at("major_radius"))
          .fail("expected minor_radius < major_radius (a torus without a hole)");
    return torus(major, minor, intParam(node, "rings", 48, 3, kMaxSteps),
                 intParam(node, "segments", 24, 3, kMaxSteps));
  }
  if (name == "plane") {
    node.expectObject({"primitive", "size", "subdivisions", "color"});
    return plane(positiveParam(node, "size", 2.0), intParam(node, "subdivisions", 1, 1, kMaxSteps));
  }
  if (name == "cube") {
    node.expectObject({"primitive", "size", "color"});
    return cube(positiveParam(node, "size", 1.0));
  }
  nameNode.fail("unknown primitive \"" + name +
                "\" (expected uv_sphere, icosphere, torus, plane or cube)");
}

Mesh inlineMesh(const JsonNode& node) {
  node.expectObject({"vertices", "triangles", "colors", "color"});
  Mesh m;
  const JsonNode vertices = node.at("vertices");
  for (std::size_t i = 0; i < vertices.arraySize(); ++i) m.positions.push_back(vertices[i].vec3());
  if (const auto colors = node.find("colors")) {
    if (colors->arraySize() != m.positions.size())
      colors->fail("expected one colour per vertex (" + std::to_string(m.positions.size()) + ")");
    for (std::size_t i = 0; i < m.positions.size(); ++i) m.colors.push_back((*colors)[i].rgb01());
  }
  const JsonNode triangles = node.at("triangles");
  const long long last = static_cast<long long>(m.positions.size()) - 1;
  for (std::size_t t = 0; t < triangles.arraySize(); ++t) {
    const JsonNode tri = triangles[t];
    if (tri.arraySize() != 3) tri.fail("expected 3 vertex indices");
    glm::uvec3 f;
    for (int k = 0; k < 3; ++k) {
      const JsonNode index = tri[static_cast<std::size_t>(k)];
      if (last < 0) index.fail("vertex index out of range: the mesh has no vertices");
      f[k] = static_cast<unsigned>(index.integer(0, last));
    }
    m.triangles.push_back(f);
  }
  if (m.triangles.empty()) triangles.fail("expected at least one triangle");
  return m;
}

}  // namespace

MeshFile readMeshParts(const JsonNode& node, const std::string& baseDir) {
  if (!node.value().is_object()) node.expectObject({});
  const int forms = int(node.has("file")) + int(node.has("primitive")) + int(node.has("vertices"));
  if (forms != 1) node.fail("expected exactly one of \"file\", \"primitive\" or \"vertices\"");
  MeshFile read;
  if (node.has("file")) {
    node.expectObject({"file", "color"});
    const std::string file = node.at("file").string();
    if (file.empty()) node.at("file").fail("expected a file name");
    read = readMeshFile((std::filesystem::path(baseDir) / file).string());
  } else {
    read.parts.push_back({"", node.has("primitive") ? primitive(node) : inlineMesh(node)});
  }
  if (const auto color = node.find("color"))
    for (MeshPart& part : read.parts)
      part.mesh.colors.assign(part.mesh.positions.size(), color->rgb01());
  return read;
}

Mesh readMeshSpec(const JsonNode& node, const std::string& baseDir, ImportSummary& summary) {
  MeshFile read = readMeshParts(node, baseDir);
  summary.add(read.summary);
  return joinParts(std::move(read));
}

Transform readTransform(const JsonNode& node) {
  node.expectObject({"scale", "rotate_deg", "translate"});
  Transform t;
  if (const auto s = node.find("scale")) {
    if (s->value().is_number()) {
      t.scale = glm::dvec3(s->numberAtLeast(0.0, false));
    } else {
      const glm::dvec3 v = s->vec3();
      for (int k = 0; k < 3; ++k)
        if (v[k] <= 0.0) (*s)[static_cast<std::size_t>(k)].fail("expected a scale > 0");
      t.scale = v;
    }
  }
  if (const auto r = node.find("rotate_deg")) t.rotateDeg = r->vec3();
  if (const auto p = node.find("translate")) t.translate = p->vec3();
  return t;
}

}  // namespace phongdiff::scene::detail
