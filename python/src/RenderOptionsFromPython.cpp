#include "RenderOptionsFromPython.hpp"

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"
#include "phongdiff/scene/RenderOptionWords.hpp"

namespace py = pybind11;

namespace phongdiff::python {

namespace {

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i)
    out += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return out;
}

template <typename Enum>
Enum wordValue(const scene::EnumWords<Enum>& words, const std::string& key, const py::handle& v) {
  const std::string word = py::isinstance<py::str>(v) ? v.cast<std::string>() : std::string();
  if (const auto value = scene::valueOf(words, word)) return *value;
  throw core::InputError(key + ": expected " + joined(scene::wordsOf(words)) + ", got " +
                         py::repr(v).cast<std::string>().substr(0, 80));
}

// "ambient,diffuse" or ["ambient", "diffuse"]; "all" for every term.
scene::Terms termsFrom(const py::handle& v) {
  std::string list;
  if (py::isinstance<py::str>(v)) {
    list = v.cast<std::string>();
  } else if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    for (const py::handle& w : v)
      list += (list.empty() ? "" : ",") + py::str(w).cast<std::string>();
  }
  if (const auto t = scene::termsNamed(list)) return *t;
  throw core::InputError("terms: expected a list of ambient, diffuse, specular, got " +
                         py::repr(v).cast<std::string>().substr(0, 80));
}

}  // namespace

PythonRenderOptions renderOptionsFrom(const py::dict& d) {
  PythonRenderOptions r;
  scene::RenderOptions& o = r.options;
  for (const auto& [k, v] : d) {
    const std::string key = py::str(k).cast<std::string>();
    if (v.is_none()) continue;
    if (key == "shader")
      o.shading = wordValue(scene::kShadingWords, key, v);
    else if (key == "terms")
      o.terms = termsFrom(v);
    else if (key == "interp")
      o.interpolation = wordValue(scene::kInterpolationWords, key, v);
    else if (key == "visibility")
      o.visibility = wordValue(scene::kVisibilityWords, key, v);
    else if (key == "planes")
      o.planes = wordValue(scene::kPlanesWords, key, v);
    else if (key == "coordinates")
      o.coordinates = wordValue(scene::kCoordinatesWords, key, v);
    else if (key == "glsl_pow")
      o.glslPow = wordValue(scene::kGlslPowWords, key, v);
    else if (key == "backend") {
      r.backend = py::str(v).cast<std::string>();
      if (!renderers::isGlBackend(r.backend))
        throw core::InputError("backend: expected llvmpipe or softpipe, got '" +
                               r.backend.substr(0, 80) + "'");
    } else if (key == "threads") {
      const long n = py::isinstance<py::int_>(v) ? v.cast<long>() : -1;
      if (n < 0 || n > 1024)
        throw core::InputError("threads: expected an integer in [0, 1024] (0: all cores), got " +
                               py::repr(v).cast<std::string>().substr(0, 80));
      o.threads = static_cast<int>(n);
    } else {
      throw core::InputError("unknown render option '" + key.substr(0, 80) +
                             "': expected shader, terms, interp, visibility, planes, "
                             "coordinates, glsl_pow, backend or threads");
    }
  }
  return r;
}

scene::RendererKind rendererKindFrom(const std::string& word) {
  if (const auto kind = scene::valueOf(scene::kRendererKindWords, word)) return *kind;
  throw core::InputError("renderer: expected " + joined(scene::wordsOf(scene::kRendererKindWords)) +
                         ", got '" + word.substr(0, 80) + "'");
}

}  // namespace phongdiff::python
