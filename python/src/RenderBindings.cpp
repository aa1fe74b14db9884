#include <mutex>

#include "Bindings.hpp"
#include "ImageArrays.hpp"
#include "RenderOptionsFromPython.hpp"
#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/compare/NonFinite.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"

namespace py = pybind11;

namespace phongdiff::python {

namespace {

// OSMesa's contexts are made current per thread, but the GL renderer was written for one
// render at a time: GL renders from several Python threads take turns.
std::mutex glMutex;

core::Image renderScene(const scene::Scene& s, scene::RendererKind kind,
                        const PythonRenderOptions& o) {
  core::MemoryBudget::require(renderers::rendererMemoryNeed(kind, s),
                              "a " + core::sizeText(s.image.width, s.image.height) + " render of " +
                                  std::to_string(s.triangleCount()) + " triangles (" +
                                  scene::rendererKindName(kind) + ")");
  std::unique_lock<std::mutex> lock(glMutex, std::defer_lock);
  if (kind == scene::RendererKind::Gl) lock.lock();
  auto renderer = renderers::makeRenderer(kind, o.backend);
  renderer->prepare(s, o.options);
  core::Image image = renderer->render();
  compare::refuseNonFinite(image, renderer->description());
  return image;
}

}  // namespace

void bindRender(py::module_& m) {
  m.def(
      "render",
      [](const scene::Scene& s, const std::string& rendererWord, const py::dict& options,
         bool returnIds) -> py::object {
        const scene::RendererKind kind = rendererKindFrom(rendererWord);
        const PythonRenderOptions o = renderOptionsFrom(options);
        core::Image image;
        {
          py::gil_scoped_release release;
          image = renderScene(s, kind, o);
        }
        if (!returnIds) return arrayFromImage(image);
        if (image.primitive.size() != static_cast<std::size_t>(image.width) * image.height)
          throw core::InputError("return_ids: the " + scene::rendererKindName(kind) +
                                 " renderer writes no triangle ids");
        return py::make_tuple(arrayFromImage(image), idsFromImage(image));
      },
      py::arg("scene"), py::arg("renderer"), py::arg("options"), py::arg("return_ids"));
}

}  // namespace phongdiff::python
