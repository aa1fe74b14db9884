// Provenance: the keys that say what made a GL image, added to the JSON outputs beside the
// description (docs/metrics.md, docs/regress.md) and read back from a golden's metadata,
// and the report's line for an image.
#include <gtest/gtest.h>

#include <algorithm>

#include "phongdiff/report/Goldens.hpp"
#include "phongdiff/report/HtmlReport.hpp"
#include "phongdiff/report/Provenance.hpp"
#include "support/TempDir.hpp"

namespace phongdiff::report {
namespace {

const ProvenanceKeys kEgl = {{"gl_platform", "egl"},
                             {"gl_device", "1"},
                             {"gl_device_detail", "/dev/dri/renderD128"},
                             {"gl_vendor", "AMD"},
                             {"gl_renderer", "AMD Radeon"},
                             {"gl_version", "4.6 (Core Profile) Mesa 25.1.0"}};

TEST(Provenance, GoldenMetadataCarriesTheKeysAndGivesThemBack) {
  test::TempDir dir;
  SuiteCase c;
  c.name = "ball";
  c.renderer = scene::RendererKind::Gl;
  c.scene = dir.write("scene.json", "{}");
  c.golden = (dir.path() / "ball.gl.exr").string();
  const nlohmann::json m = Goldens::metadata(c, "AMD Radeon / 4.6", "0.1.0", kEgl);
  EXPECT_EQ(m["description"], "AMD Radeon / 4.6");  // the keys are added, none replaced
  EXPECT_EQ(m["gl_platform"], "egl");
  EXPECT_EQ(m["gl_device_detail"], "/dev/dri/renderD128");
  ProvenanceKeys back = provenanceIn(m);
  ProvenanceKeys expected = kEgl;
  std::sort(back.begin(), back.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(back, expected);
  EXPECT_TRUE(provenanceIn(Goldens::metadata(c, "software float", "0.1.0")).empty());
}

TEST(Provenance, MadeByTextNamesThePlatformAndDevice) {
  EXPECT_EQ(madeByText("AMD Radeon / 4.6", kEgl),
            "AMD Radeon / 4.6 on egl, device 1 (/dev/dri/renderD128)");
  EXPECT_EQ(madeByText("llvmpipe / 4.5", {{"gl_platform", "osmesa"}, {"gl_device", "software"}}),
            "llvmpipe / 4.5 on osmesa");
  EXPECT_EQ(madeByText("software float", {}), "software float");
}

TEST(Provenance, TheReportListsTheLines) {
  CaseResult c;
  c.name = "ball";
  c.provenance = {"golden: llvmpipe / 4.5 on osmesa", "rendered: <AMD> on egl, device 1"};
  const std::string html = htmlReport("t", {c});
  EXPECT_NE(html.find("<li>golden: llvmpipe / 4.5 on osmesa</li>"), std::string::npos);
  EXPECT_NE(html.find("<li>rendered: &lt;AMD&gt; on egl, device 1</li>"), std::string::npos);
  EXPECT_EQ(htmlReport("t", {CaseResult{}}).find("class=\"provenance\""), std::string::npos);
}

}  // namespace
}  // namespace phongdiff::report
