#include "phongdiff/perf/BenchMatrix.hpp"
#include "phongdiff/core/TextFormat.hpp"

#include <thread>

#include <nlohmann/json.hpp>

#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::perf {

namespace {

using scene::Interpolation;
using scene::Planes;
using scene::Visibility;

RowSpec row(const std::string& renderer, const std::string& backend, int threads,
            const BenchOptions& o, scene::Shading shading) {
  RowSpec r;
  r.renderer = renderer;
  r.backend = backend;
  r.options.shading = shading;
  r.options.terms = o.terms;
  r.options.threads = threads;
  return r;
}

scene::Scene loadNamed(const std::string& file, const BenchOptions& o) {
  scene::Scene s = file == "default" ? scene::defaultScene() : scene::loadScene(file);
  if (o.size) scene::setImageSize(s, o.size->first, o.size->second);
  return s;
}

std::vector<RowSpec> matrixRows(const BenchOptions& o, scene::Shading shading) {
  const int n = benchThreads(o);
  std::vector<RowSpec> rows = {row("oracle", "llvmpipe", n, o, shading),
                               row("gl", "llvmpipe", n, o, shading),
                               row("software", "llvmpipe", n, o, shading)};
  // The independent GL program right after the software rows it is the measure of, so
  // that the two are timed seconds apart on a machine whose speed drifts over minutes.
  if (!o.glFrameTimer.empty()) rows.push_back(row("gl_frame_timer", "llvmpipe", n, o, shading));
  if (!o.quick && o.glPlatform == "osmesa") {  // the same llvmpipe through EGL
    RowSpec egl = row("gl", "llvmpipe", n, o, shading);
    egl.platform = "egl";
    rows.push_back(egl);
  }
  if (!o.quick) {
    rows.push_back(row("software", "llvmpipe", 1, o, shading));
    RowSpec precise = row("software", "llvmpipe", n, o, shading);
    precise.options.planes = Planes::Precise;
    rows.push_back(precise);
    RowSpec precise1 = precise;
    precise1.options.threads = 1;
    rows.push_back(precise1);
    // The course renderer's own choices: their cost in error shows against the rows above.
    RowSpec painter = row("software", "llvmpipe", n, o, shading);
    painter.options.visibility = Visibility::Painter;
    rows.push_back(painter);
    RowSpec affine = row("software", "llvmpipe", n, o, shading);
    affine.options.interpolation = Interpolation::Affine;
    rows.push_back(affine);
    rows.push_back(row("gl", "softpipe", 1, o, shading));
  }
  return rows;
}

}  // namespace

std::string RowSpec::label() const {
  const std::string t = std::to_string(options.threads) + "t";
  std::string s;
  if (renderer == "gl" && backend == "softpipe")
    s = "gl softpipe";  // softpipe draws on one thread whatever LP_NUM_THREADS says
  else if (renderer == "gl" || renderer == "gl_frame_timer")
    s = renderer + (platform.empty() ? "" : " " + platform) + " " + backend + " " + t;
  else
    s = renderer + " " + t;
  if (options.planes == Planes::Precise) s += " precise";
  if (options.visibility == Visibility::Painter) s += " painter (course)";
  if (options.interpolation == Interpolation::Affine) s += " affine (course)";
  return s;
}

bool RowSpec::isOracle() const {
  return renderer == "oracle" && options.planes == Planes::Llvmpipe &&
         options.visibility == Visibility::ZBuffer &&
         options.interpolation == Interpolation::Perspective;
}

bool RowSpec::isLlvmpipe() const {
  return renderer == "gl" && backend == "llvmpipe" && platform.empty() &&
         options.visibility == Visibility::ZBuffer &&
         options.interpolation == Interpolation::Perspective;
}

const char* shadingWord(scene::Shading s) {
  if (s == scene::Shading::Gouraud) return "gouraud";
  if (s == scene::Shading::Flat) return "flat";
  return "phong";
}

int benchThreads(const BenchOptions& options) {
  if (options.threads > 0) return options.threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

scene::Scene sweepSphere(int rings, int segments, int width, int height) {
  const nlohmann::json doc = {
      {"name", "sphere"},
      {"mesh", {{"primitive", "uv_sphere"}, {"rings", rings}, {"segments", segments}}},
      {"material", {{"ka", 0.1}, {"kd", {0.8, 0.5, 0.3}}, {"ks", 1.0}, {"n", 80}}},
      {"camera",
       {{"eye", {0, 0, 3.2}}, {"lookat", {0, 0, 0}}, {"up", {0, 1, 0}}, {"fovy_deg", 40}}},
      {"image", {{"width", width}, {"height", height}, {"background", {1, 1, 1}}}},
      {"ambient", {0.2, 0.2, 0.2}},
      {"lights",
       {{{"position", {3, 4, 6}}, {"intensity", {1, 1, 1}}, {"attenuation", {1, 0.02, 0.001}}}}}};
  return scene::loadScene(doc, ".", "the sweep sphere");
}

std::vector<BenchCase> benchCases(const BenchOptions& o) {
  std::vector<BenchCase> cases;
  for (const std::string& file : o.scenes) {
    const scene::Scene probe = loadNamed(file, o);  // fails now, not after an hour
    for (const scene::Shading shading : o.shadings) {
      BenchCase c;
      c.group = "matrix";
      c.name = probe.name;
      c.sceneFile = file;
      c.shading = shading;
      c.load = [file, o] { return loadNamed(file, o); };
      c.rows = matrixRows(o, shading);
      cases.push_back(std::move(c));
    }
  }
  if (!o.scaling) return cases;
  const int n = benchThreads(o);
  const auto sweepRows = [&o, n] {  // --quick: software only (one process a point)
    std::vector<RowSpec> rows = {row("software", "llvmpipe", n, o, scene::Shading::Phong)};
    if (!o.quick) rows.push_back(row("gl", "llvmpipe", n, o, scene::Shading::Phong));
    return rows;
  };
  // Triangles 1024 * 4^k at a fixed size: 2 segments (rings - 1) with segments = 32 * 2^k,
  // rings = 16 * 2^k + 1.
  const int steps = o.quick ? 2 : 6;
  const int sweepSide = o.quick ? 128 : 1024;
  for (int k = 0; k < steps; ++k) {
    const int segments = 32 << k, rings = (16 << k) + 1;
    BenchCase c;
    c.group = "triangles";
    c.name = "sphere " + std::to_string(2 * segments * (rings - 1)) + " triangles";
    c.load = [rings, segments, sweepSide] {
      return sweepSphere(rings, segments, sweepSide, sweepSide);
    };
    c.rows = sweepRows();
    cases.push_back(std::move(c));
  }
  // Pixels 256^2 .. 4096^2 with a 16384-triangle sphere.
  const int lastSide = o.quick ? 128 : 4096;
  for (int side = o.quick ? 64 : 256; side <= lastSide; side *= 2) {
    BenchCase c;
    c.group = "pixels";
    c.name = "sphere 16384 triangles at " + core::sizeText(side, side);
    c.load = [side] { return sweepSphere(65, 128, side, side); };
    c.rows = sweepRows();
    cases.push_back(std::move(c));
  }
  return cases;
}

std::uint64_t meshBytes(const scene::Scene& s) {
  std::uint64_t bytes = 0;
  for (const scene::Object& o : s.objects) {
    const scene::Mesh& m = o.mesh;
    bytes += (m.positions.size() + m.colors.size() + m.normals.size()) * sizeof(glm::dvec3) +
             m.triangles.size() * sizeof(glm::uvec3);
  }
  return bytes;
}

std::uint64_t framebufferBytes(const scene::Scene& s) {
  return static_cast<std::uint64_t>(s.image.width) * s.image.height *
         (4 * sizeof(float) + sizeof(std::int32_t));
}

std::uint64_t memoryBound(const scene::Scene& s) {
  return meshBytes(s) + 2 * framebufferBytes(s) + (std::uint64_t{64} << 20);
}

}  // namespace phongdiff::perf
