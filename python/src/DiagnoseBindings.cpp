#include <memory>
#include <utility>

#include "Bindings.hpp"
#include "ImageArrays.hpp"
#include "JsonBridge.hpp"
#include "RenderOptionsFromPython.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/diagnose/Diagnosis.hpp"
#include "phongdiff/renderers/PixelExplain.hpp"
#include "phongdiff/report/ExplainReport.hpp"
#include "phongdiff/report/PixelMatch.hpp"
#include "phongdiff/scene/ImageSize.hpp"

namespace py = pybind11;

namespace phongdiff::python {

namespace {

// diagnose's scene is rendered at the size of the user's image, as the command does.
nlohmann::json diagnoseImage(scene::Scene s, const core::Image& user,
                             const scene::RenderOptions& options) {
  scene::setImageSize(s, user.width, user.height);
  diagnose::requireDiagnosisMemory(user.width, user.height);
  diagnose::DiagnoseOptions o;
  o.render = options;
  const diagnose::Diagnosis d = diagnose::diagnose(s, user, o);
  nlohmann::json j = d.toJson();
  j["shading"] = scene::shadingName(options.shading);
  return j;
}

nlohmann::json explainImagePixel(const scene::Scene& s, const PythonRenderOptions& o, int x, int y,
                                 const std::optional<report::UserPixel>& user) {
  report::ExplainReport r;
  r.x = x;
  r.y = y;
  r.width = s.image.width;
  r.height = s.image.height;
  r.scene = s.name.empty() ? "scene" : s.name;
  r.options = report::explainOptionsText(o.options);
  // GL on the default platform and device, as the CLI without --gl-platform/--gl-device.
  renderers::PixelExplanations all =
      renderers::explainPixel(s, o.options, o.backend, gl_reference::GlOptions{}, x, y);
  r.renderers = std::move(all.renderers);
  r.glDescription = std::move(all.glDescription);
  r.glProvenance = std::move(all.glProvenance);
  if (user) r.match = report::matchUserPixel(*user, r.renderers);
  return report::explainJson(r);
}

}  // namespace

void bindDiagnose(py::module_& m) {
  m.def(
      "diagnose",
      [](const scene::Scene& s, const py::handle& image, const py::dict& options) {
        const PythonRenderOptions o = renderOptionsFrom(options);
        const core::Image user = imageFromArray(image, "image");
        nlohmann::json j;
        {
          py::gil_scoped_release release;
          j = diagnoseImage(s, user, o.options);
        }
        return toPython(j);
      },
      py::arg("scene"), py::arg("image"), py::arg("options"));
  m.def(
      "explain",
      [](const scene::Scene& s, int x, int y, const py::handle& image, bool eightBit,
         const std::string& imageName, const py::dict& options) {
        const PythonRenderOptions o = renderOptionsFrom(options);
        std::optional<report::UserPixel> user;
        scene::Scene at = s;
        if (!image.is_none()) {
          const core::Image u = imageFromArray(image, "image");
          scene::setImageSize(at, u.width, u.height);
          if (x >= 0 && y >= 0 && x < u.width && y < u.height) {
            const float* p = u.pixel(x, y);
            user = report::UserPixel{imageName, {p[0], p[1], p[2], p[3]}, eightBit};
          }
        }
        nlohmann::json j;
        {
          py::gil_scoped_release release;
          j = explainImagePixel(at, o, x, y, user);
        }
        return toPython(j);
      },
      py::arg("scene"), py::arg("x"), py::arg("y"), py::arg("image"), py::arg("eight_bit"),
      py::arg("image_name"), py::arg("options"));
}

}  // namespace phongdiff::python
