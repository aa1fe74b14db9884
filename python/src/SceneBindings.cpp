#include <memory>

#include "Bindings.hpp"
#include "ImageArrays.hpp"
#include "JsonBridge.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace py = pybind11;

namespace phongdiff::python {

void bindScene(py::module_& m) {
  py::class_<scene::Scene, std::shared_ptr<scene::Scene>>(
      m, "Scene", "A loaded, validated scene (phongdiff.load_scene makes one).")
      .def_property_readonly("width", [](const scene::Scene& s) { return s.image.width; })
      .def_property_readonly("height", [](const scene::Scene& s) { return s.image.height; })
      .def_property_readonly("name", [](const scene::Scene& s) { return s.name; })
      .def_property_readonly("triangle_count", &scene::Scene::triangleCount)
      .def(
          "with_size",
          [](const scene::Scene& s, int width, int height) {
            auto out = std::make_shared<scene::Scene>(s);
            scene::setImageSize(*out, width, height);
            return out;
          },
          py::arg("width"), py::arg("height"),
          "A copy of the scene rendered at width x height (the camera kept).")
      .def("__repr__", [](const scene::Scene& s) {
        return "<phongdiff.Scene " + (s.name.empty() ? std::string("?") : s.name) + " " +
               std::to_string(s.image.width) + "x" + std::to_string(s.image.height) + ", " +
               std::to_string(s.triangleCount()) + " triangles>";
      });
  m.def(
      "load_scene_file",
      [](const std::string& path) {
        return std::make_shared<scene::Scene>(scene::loadScene(path));
      },
      py::arg("path"), py::call_guard<py::gil_scoped_release>());
  m.def(
      "load_scene_dict",
      [](const py::handle& doc, const std::string& baseDir, const std::string& sourceName) {
        const nlohmann::json j = fromPython(doc, sourceName);
        py::gil_scoped_release release;
        return std::make_shared<scene::Scene>(scene::loadScene(j, baseDir, sourceName));
      },
      py::arg("doc"), py::arg("base_dir"), py::arg("source_name"));
  m.def("default_scene", [] { return std::make_shared<scene::Scene>(scene::defaultScene()); });
  m.def(
      "read_image",
      [](const std::string& path) {
        core::Image image;
        {
          py::gil_scoped_release release;
          image = compare::readImage(path);
        }
        return arrayFromImage(image);
      },
      py::arg("path"));
  m.def(
      "write_image",
      [](const std::string& path, const py::handle& array) {
        const core::Image image = imageFromArray(array, "image");
        py::gil_scoped_release release;
        compare::writeImage(path, image);
      },
      py::arg("path"), py::arg("image"));
}

}  // namespace phongdiff::python
