// matchUserPixel and the explain writers on an explanation made by hand: which renderer
// a pixel equals, which single term's removal explains it, and the JSON's field names.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "phongdiff/report/ExplainReport.hpp"
#include "phongdiff/report/PixelMatch.hpp"

namespace phongdiff::report {
namespace {
using ::testing::HasSubstr;

// ambient 0.1, light 0: diffuse 0.3, specular 0.2; light 2: diffuse 0.05, no specular;
// the sum 0.65 in every channel.
scene::RendererExplanation handMade(const std::string& renderer) {
  scene::RendererExplanation e;
  e.renderer = renderer;
  e.covered = true;
  e.history = {{4, 0.5}};
  e.winner = 0;
  e.triangle = 4;
  e.objectName = "thing";
  scene::ShadingTerms t;
  t.ambient = glm::dvec3(0.1);
  t.lights.push_back({0, {0, 1, 0}, 0.5, 0.25, 1.0, glm::dvec3(0.3), glm::dvec3(0.2)});
  t.lights.push_back({2, {1, 0, 0}, 0.1, 0.0, 1.0, glm::dvec3(0.05), glm::dvec3(0.0)});
  t.unclamped = glm::dvec3(0.65);
  e.terms = t;
  e.value = {0.65f, 0.65f, 0.65f, 1.0f};
  return e;
}

UserPixel pixel(float v, bool eightBit = true) {
  return {"user.png", {v, v, v, 1.0f}, eightBit};
}

TEST(PixelMatch, EqualWithinOneStepFor8BitExactlyForFloat) {
  const std::vector<scene::RendererExplanation> r = {handMade("software")};
  EXPECT_EQ(matchUserPixel(pixel(0.65f + 0.9f / 255.0f), r).equalTo,
            std::vector<std::string>{"software"});
  EXPECT_TRUE(matchUserPixel(pixel(0.65f + 1.1f / 255.0f), r).equalTo.empty());
  EXPECT_EQ(matchUserPixel(pixel(0.65f, false), r).equalTo, std::vector<std::string>{"software"});
  EXPECT_TRUE(matchUserPixel(pixel(0.6500001f, false), r).equalTo.empty());
}

TEST(PixelMatch, NamesTheMissingTerm) {
  const std::vector<scene::RendererExplanation> r = {handMade("oracle")};
  // 0.65 - 0.2: all specular (light 0's only, named as "specular" first).
  PixelMatch m = matchUserPixel(pixel(0.45f), r);
  ASSERT_TRUE(m.closest.has_value());
  EXPECT_EQ(m.closest->without, "specular");
  EXPECT_NEAR(m.closest->distance, 0.0, 1e-7);
  // 0.65 - 0.1: the ambient term.
  m = matchUserPixel(pixel(0.55f), r);
  EXPECT_EQ(m.closest->without, "ambient");
  // 0.65 - 0.05: light 2's diffuse alone.
  m = matchUserPixel(pixel(0.60f), r);
  EXPECT_EQ(m.closest->without, "light 2 diffuse");
  // 0.65 - 0.35: all diffuse.
  m = matchUserPixel(pixel(0.30f), r);
  EXPECT_EQ(m.closest->without, "diffuse");
}

TEST(ExplainReport, JsonAndTextNameEveryTerm) {
  ExplainReport report;
  report.x = 3;
  report.y = 5;
  report.renderers = {handMade("software"), handMade("gl"), handMade("oracle")};
  report.match = matchUserPixel(pixel(0.45f), report.renderers);
  const nlohmann::json j = explainJson(report);
  EXPECT_EQ(j["pixel"]["x"], 3);
  EXPECT_EQ(j["pixel"]["y"], 5);
  for (const char* r : {"software", "gl", "oracle"}) {
    const nlohmann::json& e = j["renderers"][r];
    for (const char* key : {"covered", "triangle", "object", "barycentrics", "depth", "position",
                            "normal", "color", "ambient", "lights", "unclamped", "value"})
      EXPECT_TRUE(e.contains(key)) << key;
    EXPECT_EQ(e["lights"][1]["light"], 2);
    EXPECT_EQ(e["lights"][0]["n_dot_l"], 0.5);
    EXPECT_EQ(e["lights"][0]["r_dot_v"], 0.25);
  }
  EXPECT_EQ(j["image"]["closest"]["without"], "specular");
  const std::string text = explainText(report);
  EXPECT_THAT(text, HasSubstr("light 2")) << text;
  EXPECT_THAT(text, HasSubstr("without specular")) << text;
}

}  // namespace
}  // namespace phongdiff::report
