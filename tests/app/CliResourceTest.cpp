// Peak memory of the largest runs the tests can afford, against the up-front estimate
// that --max-memory is checked with: the estimate must be an upper bound of the real
// peak (else the budget would let a run through that then exceeds it). Frame time is
// reported, not asserted (docs/reliability.md has the figures).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"
#include "phongdiff/compare/ComparisonMemory.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/gl_reference/GlMemoryNeed.hpp"
#include "phongdiff/scene/ImageSize.hpp"
#include "phongdiff/scene/SceneLoader.hpp"
#include "phongdiff/software/MemoryNeed.hpp"

namespace phongdiff::test {
namespace {

#if defined(PHONGDIFF_SANITIZED)
constexpr bool kSanitized = true;  // ASan's shadow memory and quarantine change every peak
#else
constexpr bool kSanitized = false;
#endif

struct Peak {
  int exitCode = -1;
  std::uint64_t residentBytes = 0;
  double seconds = 0;
};

// Runs phongdiff and returns its own peak resident size (wait4: that child alone).
Peak measure(const std::string& args) {
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cmd = std::string("exec '") + PHONGDIFF_EXE + "' " + args + " >/dev/null";
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(pid, &status, 0, &usage);
  Peak p;
  p.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  p.residentBytes = static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return p;
}

std::string sphereJson(int rings, int segments) {
  return R"({"mesh": {"primitive": "uv_sphere", "rings": )" + std::to_string(rings) +
         R"(, "segments": )" + std::to_string(segments) + R"(},
    "camera": {"eye": [0, 0, 5], "lookat": [0, 0, 0], "up": [0, 1, 0], "fovy_deg": 40},
    "image": {"width": 64, "height": 64},
    "material": {"ka": 0.1, "kd": 0.8, "ks": 0.5, "n": 10}, "ambient": [0.2, 0.2, 0.2],
    "lights": [{"position": [3, 3, 5], "intensity": [1, 1, 1]}]})";
}

// The whole process: the loaded scene (about 100 B per triangle in double), the
// libraries and the estimate of the renderer and of writing its image.
std::uint64_t estimate(const std::string& renderer, const scene::Scene& s) {
  const std::uint64_t base = std::uint64_t(64) << 20;  // executable, libraries, heap slack
  const std::uint64_t sceneBytes = s.triangleCount() * 100;
  const std::uint64_t write = compare::imageWriteNeed(s.image.width, s.image.height);
  if (renderer == "gl") return base + sceneBytes + gl_reference::glMemoryNeed(s) + write;
  return base + sceneBytes +
         software::memoryNeed(
             s, renderer == "oracle" ? software::Precision::Double : software::Precision::Float) +
         write;
}

class RenderPeak : public ::testing::TestWithParam<std::tuple<std::string, int, int, int>> {};

TEST_P(RenderPeak, StaysBelowTheUpFrontEstimate) {
  if (kSanitized) GTEST_SKIP() << "peaks are not meaningful under AddressSanitizer";
  const auto [renderer, rings, segments, size] = GetParam();
  TempDir d;
  const std::string json = sphereJson(rings, segments);
  d.write("sphere.json", json);
  scene::Scene s = scene::loadScene(nlohmann::json::parse(json), "", "sphere.json");
  scene::setImageSize(s, size, size);
  const std::uint64_t need = estimate(renderer, s);
  const Peak p =
      measure("render '" + d.file("sphere.json") + "' --renderer " + renderer + " --size " +
              std::to_string(size) + "x" + std::to_string(size) + " -o '" + d.file("o.exr") + "'");
  ASSERT_EQ(p.exitCode, 0);
  std::printf("%s %zu triangles %dx%d: peak %s, estimate %s, %.2f s\n", renderer.c_str(),
              s.triangleCount(), size, size, core::formatBytes(p.residentBytes).c_str(),
              core::formatBytes(need).c_str(), p.seconds);
  EXPECT_LE(p.residentBytes, need) << "the estimate is not an upper bound";
  // And not a wild one either: a budget far above the need refuses runs that would fit.
  EXPECT_GE(p.residentBytes * 3, need) << "the estimate is more than 3x the peak";
}

INSTANTIATE_TEST_SUITE_P(LargeImageAndLargeMesh, RenderPeak,
                         ::testing::Values(std::make_tuple(std::string("software"), 16, 32, 4096),
                                           std::make_tuple(std::string("oracle"), 16, 32, 4096),
                                           std::make_tuple(std::string("gl"), 16, 32, 4096),
                                           std::make_tuple(std::string("software"), 512, 1024, 256),
                                           std::make_tuple(std::string("oracle"), 512, 1024, 256),
                                           std::make_tuple(std::string("gl"), 512, 1024, 256)),
                         [](const auto& info) {
                           return std::string(std::get<0>(info.param)) + "_" +
                                  std::to_string(2 * std::get<1>(info.param) *
                                                 std::get<2>(info.param)) +
                                  "_tri_" + std::to_string(std::get<3>(info.param)) + "px";
                         });

}  // namespace
}  // namespace phongdiff::test
