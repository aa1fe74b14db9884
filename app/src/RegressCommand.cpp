#include "RegressCommand.hpp"

#include "RendererFactory.hpp"
#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/core/TextFormat.hpp"
#include "phongdiff/report/RegressRun.hpp"

namespace phongdiff::app {

int runRegress(const RegressArgs& args, const std::string& program) {
  if (args.update && args.updateMissing)
    throw core::InputError("--update and --update-missing: give one of them");
  report::RegressOptions o;
  o.suite = args.suite;
  o.out = args.out;
  o.update = args.update          ? report::GoldenUpdate::Failing
             : args.updateMissing ? report::GoldenUpdate::Missing
                                  : report::GoldenUpdate::None;
  if (!args.shard.empty()) o.shard = report::Shard::parse(args.shard);
  o.caseName = args.caseName;
  o.version = PHONGDIFF_VERSION;
  o.program = program;
  const auto make = [](const std::string& name, const std::string& backend) {
    return makeRenderer(name, backend);
  };
  // One renderer at a time; the tested image, the golden, their comparison and outputs.
  const auto requireMemory = [](const std::string& name, const scene::Scene& s) {
    const int w = s.image.width, h = s.image.height;
    core::MemoryBudget::require(rendererMemoryNeed(name, s) + 2 * compare::imageNeed(w, h) +
                                    compare::comparisonNeed(w, h) + compare::imageWriteNeed(w, h),
                                "a " + core::sizeText(w, h) + " regress case of " +
                                    std::to_string(s.triangleCount()) + " triangles (" + name +
                                    ")");
  };
  return report::runRegress(o, make, requireMemory);
}

}  // namespace phongdiff::app
