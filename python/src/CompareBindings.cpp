#include <filesystem>
#include <optional>

#include "Bindings.hpp"
#include "ImageArrays.hpp"
#include "JsonBridge.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/compare/ComparisonPictures.hpp"
#include "phongdiff/compare/ComparisonSummary.hpp"
#include "phongdiff/compare/DifferenceClasses.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/SignedHeatmap.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/OutputDirectory.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/report/CompareReport.hpp"
#include "phongdiff/report/ComparisonJson.hpp"
#include "phongdiff/report/Verdict.hpp"

namespace py = pybind11;

namespace phongdiff::python {

namespace {

// One judged comparison, as `compare` makes it: the images are kept for the report.
struct PyComparison {
  core::Image a, b;
  std::string labelA, labelB;
  report::Tolerance tolerance;
  compare::Comparison comparison;
  report::Verdict verdict;
  nlohmann::json json() const { return report::comparisonJson(comparison, tolerance, verdict); }
};

// A path (str or os.PathLike) is read as compare reads it; anything else is an array.
core::Image imageFrom(const py::handle& o, const std::string& what, std::string& label) {
  const py::object os = py::module_::import("os");
  if (py::isinstance<py::str>(o) || py::isinstance(o, os.attr("PathLike"))) {
    const std::string path = os.attr("fspath")(o).cast<std::string>();
    label = std::filesystem::path(path).filename().string();
    py::gil_scoped_release release;
    return compare::readImage(path);
  }
  label = what;
  return imageFromArray(o, "image " + what);
}

std::shared_ptr<PyComparison> compareImages(const py::handle& a, const py::handle& b,
                                            const py::handle& tolerance, double overThreshold,
                                            bool ignoreAa, const py::handle& mask) {
  auto p = std::make_shared<PyComparison>();
  p->a = imageFrom(a, "a", p->labelA);
  p->b = imageFrom(b, "b", p->labelB);
  if (p->labelA == p->labelB) p->labelA = "a", p->labelB = "b";
  std::optional<core::Image> maskImage;
  std::string maskLabel;
  if (!mask.is_none()) maskImage = imageFrom(mask, "mask", maskLabel);
  if (!tolerance.is_none())
    p->tolerance = report::Tolerance::fromJson(fromPython(tolerance, "tolerance"), "tolerance");
  py::gil_scoped_release release;
  core::MemoryBudget::require(
      compare::comparisonNeed(p->a.width, p->a.height),
      "comparing two " + core::sizeText(p->a.width, p->a.height) + " images");
  p->comparison = compare::compare(p->a, p->b,
                                   {.edgeTolerancePx = p->tolerance.edgeTolerancePx,
                                    .overThreshold = overThreshold,
                                    .mask = maskImage ? &*maskImage : nullptr,
                                    .ignoreAa = ignoreAa});
  p->verdict = report::judge(p->comparison, p->a, p->b, p->tolerance);
  return p;
}

std::string writeReport(const PyComparison& p, const std::string& dir) {
  std::vector<std::string> names = compare::comparisonPictureNames();
  names.insert(names.end(), {"comparison.json", report::kReportName});
  core::OutputDirectory out(dir, names);
  compare::writeComparisonPictures(out, p.a, p.b, p.comparison, {{}, {p.labelA, p.labelB}});
  const nlohmann::json j = p.json();
  out.write("comparison.json",
            [&j](const std::string& path) { core::writeTextFileAtomic(path, j.dump(2) + "\n"); });
  report::writeCompareReport(out, "compare: " + p.labelA + " vs " + p.labelB,
                             p.labelA + " vs " + p.labelB, p.comparison, p.verdict, p.tolerance,
                             p.labelA, p.labelB);
  out.commit();
  return (std::filesystem::path(dir) / report::kReportName).string();
}

}  // namespace

void bindCompare(py::module_& m) {
  py::class_<PyComparison, std::shared_ptr<PyComparison>>(m, "Comparison")
      .def_property_readonly("json", [](const PyComparison& p) { return toPython(p.json()); })
      .def_property_readonly("metrics",
                             [](const PyComparison& p) { return toPython(p.comparison.toJson()); })
      .def_property_readonly(
          "classes",
          [](const PyComparison& p) { return toPython(p.comparison.toJson()["classes"]); })
      .def_property_readonly("verdict",
                             [](const PyComparison& p) { return toPython(p.verdict.toJson()); })
      .def_property_readonly("passed",
                             [](const PyComparison& p) { return p.verdict.exitCode() == 0; })
      .def_property_readonly(
          "outcome", [](const PyComparison& p) { return report::outcomeName(p.verdict.outcome); })
      .def_property_readonly("verdict_lines",
                             [](const PyComparison& p) { return p.verdict.summaryLines(); })
      .def_property_readonly(
          "summary_lines",
          [](const PyComparison& p) { return compare::summaryLines(p.comparison); })
      .def_property_readonly("worst_pixel",
                             [](const PyComparison& p) -> py::object {
                               const auto w = compare::worstShadingPixel(p.comparison);
                               if (!w) return py::none();
                               py::dict d;
                               d["x"] = w->x;
                               d["y"] = w->y;
                               d["error"] = w->error;
                               d["same_triangle"] = w->sameTriangle;
                               return d;
                             })
      .def("heatmap",
           [](const PyComparison& p) {
             core::Image h;
             {
               py::gil_scoped_release release;
               h = compare::renderHeatmap(p.comparison.errors);
             }
             return arrayFromImage(h);
           })
      .def("signed_map",
           [](const PyComparison& p) {
             core::Image h;
             {
               py::gil_scoped_release release;
               h = compare::renderSignedHeatmap(p.comparison.errors, {}, {p.labelA, p.labelB});
             }
             return arrayFromImage(h);
           })
      .def(
          "report_html",
          [](const PyComparison& p, const std::string& dir) {
            py::gil_scoped_release release;
            return writeReport(p, dir);
          },
          py::arg("directory"));
  m.def("compare", &compareImages, py::arg("a"), py::arg("b"), py::arg("tolerance"),
        py::arg("over_threshold"), py::arg("ignore_aa"), py::arg("mask"));
  m.def("half_step", [] { return compare::kHalfStep; });
}

}  // namespace phongdiff::python
