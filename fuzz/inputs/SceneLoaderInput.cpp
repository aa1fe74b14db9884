// The scene loader through the CLI's path (a file on disk, JSON errors included), then
// the promise that matters most: no renderer writes a non-finite pixel for a scene the
// loader accepts. Both software precisions render it at 16x16.
#include <string>

#include "FuzzInputs.hpp"
#include "Promises.hpp"
#include "Scratch.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::fuzz {

namespace {

// Loading stays bounded by the loader's own limits; rendering more triangles than this
// at 16x16 would only slow the fuzzer down without reaching new code.
constexpr std::size_t kMaxRenderedTriangles = 20000;

// The options come from the input so that a saved input replays the same render.
scene::RenderOptions optionsFor(Bytes data) {
  std::uint32_t h = 2166136261u;  // FNV-1a
  for (const std::uint8_t b : data) h = (h ^ b) * 16777619u;
  scene::RenderOptions o;
  o.threads = 1;
  o.shading = static_cast<scene::Shading>(h % 3);
  o.interpolation = static_cast<scene::Interpolation>((h >> 2) % 2);
  o.visibility = static_cast<scene::Visibility>((h >> 3) % 2);
  o.planes = static_cast<scene::Planes>((h >> 4) % 2);
  o.coordinates = static_cast<scene::Coordinates>((h >> 5) % 3);
  o.terms = {((h >> 7) % 4) != 0, ((h >> 9) % 4) != 0, ((h >> 11) % 4) != 0};
  return o;
}

void renderFinite(const scene::Scene& s, software::Precision precision,
                  const scene::RenderOptions& options) {
  // One renderer per precision for the whole run: its thread pool is made once.
  static software::SoftwareRenderer floatRenderer(software::Precision::Float);
  static software::SoftwareRenderer doubleRenderer(software::Precision::Double);
  software::SoftwareRenderer& r =
      precision == software::Precision::Float ? floatRenderer : doubleRenderer;
  core::Image image;
  try {
    r.prepare(s, options);
    image = r.render();
  } catch (const core::InputError& e) {
    throw BrokenPromise(std::string("the loader accepted a scene the renderer refused: ") +
                        e.what());
  }
  checkImage(image, s.sourcePath + ": " + r.description() + " render", false);
}

}  // namespace

Outcome sceneLoaderInput(Bytes data) {
  const std::string path = writeScratchFile(
      "scene.json", std::string_view(reinterpret_cast<const char*>(data.data()), data.size()));
  scene::Scene s;
  try {
    s = scene::loadScene(path);
  } catch (const core::InputError&) {
    return Outcome::kRefused;
  }
  checkScene(s);
  if (s.triangleCount() > kMaxRenderedTriangles) return Outcome::kAccepted;
  scene::setImageSize(s, 16, 16);
  renderFinite(s, software::Precision::Float, optionsFor(data));
  scene::RenderOptions exact;
  exact.threads = 1;
  renderFinite(s, software::Precision::Double, exact);
  return Outcome::kAccepted;
}

}  // namespace phongdiff::fuzz
