#include "phongdiff/report/RegressRun.hpp"
#include "phongdiff/core/TextFormat.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <vector>

#include "RegressRecord.hpp"
#include "ResultsJson.hpp"
#include "phongdiff/compare/Comparison.hpp"
#include "phongdiff/compare/FlipPictures.hpp"
#include "phongdiff/compare/Heatmap.hpp"
#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/compare/SignedHeatmap.hpp"
#include "phongdiff/core/AtomicFile.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/OptionError.hpp"
#include "phongdiff/core/OutputDirectory.hpp"
#include "phongdiff/report/Goldens.hpp"
#include "phongdiff/report/HtmlReport.hpp"
#include "phongdiff/report/JUnitReport.hpp"
#include "phongdiff/report/ShellCommand.hpp"
#include "phongdiff/report/Suite.hpp"
#include "phongdiff/report/Verdict.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::report {

namespace {

namespace fs = std::filesystem;

struct Rendered {
  core::Image image;
  std::string description;
  ProvenanceKeys provenance;
};

Rendered renderCase(const SuiteCase& c, const scene::Scene& s, scene::RendererKind renderer,
                    const RendererMaker& make) {
  auto r = make(renderer, c.backend);
  r->prepare(s, c.options);
  Rendered out{r->render(), r->description(), r->provenance()};
  return out;
}

std::vector<std::string> outputNames(const Suite& suite) {
  std::vector<std::string> names = {"junit.xml", "results.json", "report.html"};
  for (const SuiteCase& c : suite.cases)
    for (const char* suffix : {".rendered.exr", ".rendered.png", ".golden.png", ".heatmap.png",
                               ".signed.png", ".flip.png"})
      names.push_back(c.name + suffix);
  return names;
}

// A private directory for an outside command's {out}, removed afterwards.
struct CommandDir {
  fs::path path;
  CommandDir() {
    std::string pattern = (fs::temp_directory_path() / "phongdiff-regress-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error("cannot create a temporary directory under " +
                               fs::temp_directory_path().string());
    path = pattern;
  }
  ~CommandDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// The tested image of a command case: runs the command and reads its {out}. A failing
// command or an unreadable output is the case's error, not the suite's.
std::optional<core::Image> runCommandCase(const SuiteCase& c, const scene::Scene& s,
                                          const Suite& suite, const RegressOptions& o,
                                          RegressRecord& rec) {
  CommandDir dir;
  const std::string out = (dir.path / (c.name + c.outExtension)).string();
  rec.command = substitutePlaceholders(c.command, {{"scene", fs::absolute(c.scene).string()},
                                                   {"out", out},
                                                   {"width", std::to_string(s.image.width)},
                                                   {"height", std::to_string(s.image.height)},
                                                   {"phongdiff", o.executable}});
  rec.description = "command: " + c.command;
  const fs::path suiteDir = fs::absolute(suite.file).parent_path();
  // The command's phongdiff is the one running it, not whichever is on PATH.
  std::map<std::string, std::string> environment;
  if (!o.executable.empty()) environment["PHONGDIFF"] = o.executable;
  const CommandOutcome outcome =
      runShellCommand(rec.command, suiteDir.string(), c.timeoutSeconds, environment);
  if (!outcome.ok()) {
    rec.result.error = "the command " + outcome.describe();
    return std::nullopt;
  }
  std::error_code ec;
  if (!fs::exists(out, ec)) {
    rec.result.error = "the command exited with status 0 but wrote no {out} image";
    return std::nullopt;
  }
  try {
    core::Image image = compare::readImage(out);
    rec.testedEncoding = compare::pixelEncodingOf(out);
    return image;
  } catch (const core::InputError& e) {
    rec.result.error = std::string("the command's {out} image is unreadable: ") + e.what();
    return std::nullopt;
  }
}

void printRecord(const RegressRecord& rec) {
  const CaseResult& r = rec.result;
  std::printf("%s %s (%.2f s)", r.failed() ? "FAIL" : outcomeName(r.verdict.outcome),
              r.name.c_str(), r.seconds);
  const std::string figures = r.metrics ? figuresText(*r.metrics) : std::string();
  if (!figures.empty()) std::printf(": %s", figures.c_str());
  std::printf("\n");
  if (!rec.goldenUpdate.empty())
    std::printf("  golden %s: %s\n", rec.goldenUpdate.c_str(), rec.suiteCase.golden.c_str());
  if (!r.error.empty()) std::printf("  %s\n", r.error.c_str());
  if (r.failed() && r.error.empty())
    for (const std::string& line : r.verdict.summaryLines()) std::printf("%s\n", line.c_str());
  if (rec.goldenStale)
    std::printf("  note: the golden was made from another version of the scene file\n");
  if (r.failed() && !r.updateCommand.empty())
    std::printf("  to accept this image as the golden: %s\n", r.updateCommand.c_str());
}

// compare()'s options for a case: its edge tolerance, and ꟻLIP when asked for, the golden
// (linear, an EXR) as its reference.
compare::CompareOptions compareOptions(const RegressOptions& o, const SuiteCase& c,
                                       const RegressRecord& rec) {
  compare::CompareOptions options{c.tolerance.edgeTolerancePx};
  if (o.flip || c.tolerance.needsFlip())
    options.flip = compare::FlipRequest{o.flip.value_or(compare::FlipOptions{}),
                                        compare::FlipReference::A,
                                        compare::PixelEncoding::Linear,
                                        rec.testedEncoding,
                                        c.golden,
                                        "the tested image"};
  return options;
}

}  // namespace

int runRegress(const RegressOptions& o, const RendererMaker& make,
               const MemoryCheck& requireMemory) {
  const Suite suite = Suite::load(o.suite);
  std::vector<const SuiteCase*> selected;
  for (std::size_t i = 0; i < suite.cases.size(); ++i) {
    const SuiteCase& c = suite.cases[i];
    if (!o.caseName.empty() && c.name != o.caseName) continue;
    if (o.shard && !o.shard->selects(i)) continue;
    selected.push_back(&c);
  }
  if (!o.caseName.empty() && selected.empty()) {
    std::string names;
    for (const SuiteCase& c : suite.cases) names += (names.empty() ? "" : ", ") + c.name;
    bool exists = false;
    for (const SuiteCase& c : suite.cases) exists = exists || c.name == o.caseName;
    throw core::OptionError("case",
                            exists ? "case '" + o.caseName + "' is not in shard " + o.shard->text()
                                   : "no case '" + o.caseName.substr(0, 40) + "' in " + o.suite +
                                         " (its cases: " + names + ")");
  }

  core::OutputDirectory out(o.out, outputNames(suite));
  // Every scene is loaded before anything is rendered or written: a bad scene is the
  // suite's fault (exit 2) and must not leave some goldens rewritten.
  std::vector<scene::Scene> scenes;
  for (const SuiteCase* c : selected) {
    scene::Scene s = scene::loadScene(c->scene);
    if (c->size) scene::setImageSize(s, c->size->first, c->size->second);
    if (c->command.empty())
      requireMemory(c->renderer, s);
    else
      requireMemory(c->goldenRenderer, s);
    scenes.push_back(std::move(s));
  }

  std::vector<RegressRecord> records;
  std::printf("phongdiff regress: %s, %zu of %zu cases%s\n", suite.name.c_str(), selected.size(),
              suite.cases.size(), o.shard ? (" (shard " + o.shard->text() + ")").c_str() : "");
  for (std::size_t k = 0; k < selected.size(); ++k) {
    const SuiteCase& c = *selected[k];
    const scene::Scene& s = scenes[k];
    const auto start = std::chrono::steady_clock::now();
    RegressRecord rec;
    rec.suiteCase = c;
    CaseResult& r = rec.result;
    r.name = c.name;
    r.tolerance = c.tolerance;
    if (o.updateCommand) r.updateCommand = o.updateCommand(c.name);
    r.labelA = "golden (" + scene::rendererKindName(c.goldenMaker()) + ")";
    r.labelB = c.command.empty() ? "rendered (" + scene::rendererKindName(c.renderer) + ")"
                                 : "outside command";

    std::optional<core::Image> tested;
    if (c.command.empty()) {
      Rendered rendered = renderCase(c, s, c.renderer, make);
      rec.description = rendered.description;
      rec.provenance = rendered.provenance;
      tested = std::move(rendered.image);
    } else {
      tested = runCommandCase(c, s, suite, o, rec);
    }
    // The golden's maker: the case's own render, or for a command case golden_renderer.
    const auto makeGolden = [&]() -> Rendered {
      if (c.command.empty()) return {*tested, rec.description, rec.provenance};
      return renderCase(c, s, c.goldenRenderer, make);
    };
    const auto storeGolden = [&](const char* what) {
      const Rendered g = makeGolden();
      Goldens::write(c, g.image, Goldens::metadata(c, g.description, o.version, g.provenance));
      rec.goldenUpdate = what;
    };

    if (!Goldens::exists(c) && o.update != GoldenUpdate::None) storeGolden("written");

    // Compares the tested image with the golden as it is now on disk.
    std::optional<core::Image> golden;
    const auto judgeNow = [&]() {
      golden.reset();
      r.metrics.reset();
      r.flip.clear();
      r.verdict = Verdict{};
      if (!tested) return;  // the command's error stays the case's error
      r.error.clear();
      if (!Goldens::exists(c)) {
        r.error = "no golden" +
                  (o.missingGoldenAdvice.empty() ? "" : ": " + o.missingGoldenAdvice) + " (" +
                  c.golden + ")";
        return;
      }
      try {
        golden = compare::readImage(c.golden);
      } catch (const core::InputError& e) {
        r.error = std::string("the golden is unreadable: ") + e.what();
        return;
      }
      if (golden->width != tested->width || golden->height != tested->height) {
        r.error = "image sizes differ: golden " + core::sizeText(golden->width, golden->height) +
                  " vs " + core::sizeText(tested->width, tested->height);
        return;
      }
      std::optional<compare::Comparison> compared;
      try {
        compared = compare::compare(*golden, *tested, compareOptions(o, c, rec));
      } catch (const core::InputError& e) {  // ꟻLIP of a command's non-finite image
        r.error = e.what();
        return;
      }
      const compare::Comparison& cmp = *compared;
      r.metrics = cmp.metrics;
      r.verdict = judge(cmp, *golden, *tested, c.tolerance);
      out.write(c.name + ".heatmap.png",
                [&](const std::string& path) { compare::writeHeatmap(path, cmp.errors); });
      r.heatmap = c.name + ".heatmap.png";
      // Which way each pixel is off: red where the golden is brighter, blue where the render is.
      out.write(c.name + ".signed.png", [&](const std::string& path) {
        compare::writeSignedHeatmap(path, cmp.errors, {}, {r.labelA, r.labelB});
      });
      r.signedHeatmap = c.name + ".signed.png";
      if (cmp.flip) {
        out.write(c.name + ".flip.png", [&](const std::string& path) {
          compare::writeFlipMap(path, *cmp.flip, *cmp.metrics.flip);
        });
        r.flip = c.name + ".flip.png";
      }
    };
    judgeNow();
    // --update accepts the new image of a failing case (not of one whose command
    // failed: there is no new image to accept).
    if (o.update == GoldenUpdate::Failing && r.failed() && tested && rec.goldenUpdate.empty()) {
      storeGolden("rewritten");
      judgeNow();
    }
    if (const auto meta = Goldens::readMetadata(c)) {
      rec.goldenDescription = meta->value("description", "");
      rec.goldenProvenance = provenanceIn(*meta);
      rec.goldenStale = meta->value("scene_fnv1a64", "") != Goldens::fileHash(c.scene);
    }

    if (tested) {
      for (const char* ext : {".rendered.exr", ".rendered.png"})
        out.write(c.name + ext, [&](const std::string& p) { compare::writeImage(p, *tested); });
      r.imageB = c.name + ".rendered.png";
    }
    if (golden) {
      out.write(c.name + ".golden.png",
                [&](const std::string& p) { compare::writeImage(p, *golden); });
      r.imageA = c.name + ".golden.png";
    }
    if (!rec.goldenDescription.empty())
      r.provenance.push_back("golden: " + madeByText(rec.goldenDescription, rec.goldenProvenance));
    if (!rec.description.empty())
      r.provenance.push_back("rendered: " + madeByText(rec.description, rec.provenance));
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    printRecord(rec);
    records.push_back(std::move(rec));
  }

  std::vector<CaseResult> results;
  for (const RegressRecord& rec : records) results.push_back(rec.result);
  out.write("junit.xml", [&](const std::string& p) { writeJUnit(p, suite.name, results); });
  out.write("results.json", [&](const std::string& p) {
    core::writeTextFileAtomic(p, resultsJson(suite, o, records).dump(2) + "\n");
  });
  // The images are in place: the report looks them up as it is made.
  out.write("report.html", [&](const std::string& p) {
    HtmlOptions html;
    html.imageDir = fs::path(p).parent_path().string();
    writeHtmlReport(p, "phongdiff regress: " + suite.name, results, html);
  });
  out.commit();
  int failed = 0;
  for (const CaseResult& r : results) failed += r.failed() ? 1 : 0;
  std::printf("%s: %d of %zu cases failed -> %s\n", failed ? "FAIL" : "PASS", failed,
              results.size(), o.out.c_str());
  return failed ? 1 : 0;
}

}  // namespace phongdiff::report
