// diagnose on renders made by an independent, course-style renderer
// (tests/diagnose/course_renderer.py: Python and numpy, none of phongdiff's code), each with
// one mistake of the vocabulary: diagnose must name that mistake first, and `correct` for
// the correct render. Its coverage differs from phongdiff's on edges, as a user's would.
#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "phongdiff/compare/ImageIO.hpp"
#include "phongdiff/diagnose/Diagnosis.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"

namespace phongdiff::diagnose {
namespace {

namespace fs = std::filesystem;

const std::string kCourseScene = PHONGDIFF_SOURCE_DIR "/tests/diagnose/scenes/course.json";

struct Case {
  std::string expected;  // what diagnose must name first
  std::string mistakes;  // course renderer --mistake flags, comma-separated
  scene::Shading shading = scene::Shading::Phong;
};

std::string shaderWord(scene::Shading s) {
  return s == scene::Shading::Gouraud ? "gouraud" : s == scene::Shading::Flat ? "flat" : "phong";
}

// Renders `scene` with the course renderer into a PNG; "" when Python with numpy is absent.
std::string courseRender(const std::string& scenePath, const Case& c, const std::string& size,
                         const std::string& name) {
  const std::string python = COURSE_PYTHON;
  if (python.empty()) return "";
  fs::create_directories(DIAGNOSE_TEST_OUT);
  const std::string out = std::string(DIAGNOSE_TEST_OUT) + "/" + name + ".png";
  std::string cmd = python + " " PHONGDIFF_SOURCE_DIR "/tests/diagnose/course_renderer.py '" +
                    scenePath + "' '" + out + "' --size " + size + " --shader " +
                    shaderWord(c.shading);
  std::string rest = c.mistakes;
  while (!rest.empty()) {
    const auto comma = rest.find(',');
    cmd += " --mistake " + rest.substr(0, comma);
    rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
  }
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return out;
}

Diagnosis diagnoseFile(const std::string& scenePath, const std::string& png,
                       scene::Shading shading) {
  const core::Image user = compare::readImage(png);
  scene::Scene s = scene::loadScene(scenePath);
  scene::setImageSize(s, user.width, user.height);
  DiagnoseOptions options;
  options.render.shading = shading;
  return diagnose(s, user, options);
}

std::string caseName(const Case& c) {
  std::string n = c.expected + "_" + shaderWord(c.shading);
  for (char& ch : n)
    if (ch == '+') ch = '_';
  return n;
}

class CourseMistake : public ::testing::TestWithParam<Case> {};

TEST_P(CourseMistake, IsNamedFirst) {
  const Case& c = GetParam();
  const std::string png = courseRender(kCourseScene, c, "160x120", caseName(c));
  if (png.empty()) GTEST_SKIP() << "no Python 3 with numpy for the course renderer";
  const Diagnosis d = diagnoseFile(kCourseScene, png, c.shading);
  EXPECT_EQ(d.best().variant.name(), c.expected) << d.headline();
  EXPECT_EQ(d.finding, c.expected == "correct" ? Finding::Correct : Finding::Mistake)
      << d.headline();
  // The explanation leaves only edge pixels: most of the image matches it.
  EXPECT_GT(d.best().score.matchedShare, 0.9) << d.headline();
}

INSTANTIATE_TEST_SUITE_P(
    Vocabulary, CourseMistake,
    ::testing::Values(
        Case{"correct", ""}, Case{"correct", "", scene::Shading::Gouraud},
        Case{"correct", "", scene::Shading::Flat}, Case{"mirror_x", "mirror_x"},
        Case{"flip_y", "flip_y"}, Case{"painter", "painter"}, Case{"affine", "affine"},
        Case{"unclamped", "unclamped", scene::Shading::Gouraud}, Case{"wrap", "wrap"},
        Case{"per_face_lighting", "per_face_lighting"}, Case{"other_shading", "other_shading"},
        Case{"other_shading", "other_shading", scene::Shading::Gouraud},
        Case{"no_ambient", "no_ambient"}, Case{"no_diffuse", "no_diffuse"},
        Case{"no_specular", "no_specular"}, Case{"specular_no_gate", "specular_no_gate"},
        Case{"blinn", "blinn"}, Case{"normals_flipped", "normals_flipped"},
        Case{"swap_rb", "swap_rb"}, Case{"gamma", "gamma"},
        Case{"mirror_x+painter", "mirror_x,painter"}, Case{"flip_y+blinn", "flip_y,blinn"}),
    [](const ::testing::TestParamInfo<Case>& info) { return caseName(info.param); });

// The course scene (9,999 triangles, three lights) when it is present, at 96x96.
class CourseH3 : public ::testing::TestWithParam<Case> {};

TEST_P(CourseH3, IsNamedFirst) {
  const std::string h3 = PHONGDIFF_SHARED_DATA "/h3/scene.json";
  if (!fs::exists(h3)) GTEST_SKIP() << "no course scene at " << h3;
  const Case& c = GetParam();
  const std::string png = courseRender(h3, c, "96x96", "h3_" + caseName(c));
  if (png.empty()) GTEST_SKIP() << "no Python 3 with numpy for the course renderer";
  const Diagnosis d = diagnoseFile(h3, png, c.shading);
  EXPECT_EQ(d.best().variant.name(), c.expected) << d.headline();
}

INSTANTIATE_TEST_SUITE_P(Vocabulary, CourseH3,
                         ::testing::Values(Case{"correct", ""}, Case{"mirror_x", "mirror_x"},
                                           Case{"other_shading", "other_shading"},
                                           Case{"gamma", "gamma"}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return caseName(info.param);
                         });

}  // namespace
}  // namespace phongdiff::diagnose
