// phongdiff bench --quick (docs/performance.md): the three tables are whole and their
// figures make sense, the plots are drawn when matplotlib is there, the memory bound
// holds, and bad arguments exit 2 with nothing written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"

namespace phongdiff::test {
namespace {

using nlohmann::json;

std::string sphereScene() {
  return std::string(PHONGDIFF_SOURCE_DIR) + "/data/scenes/sphere.json";
}

bool matplotlibPresent() {
  return std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0;
}

const json* rowLabelled(const json& c, const std::string& label) {
  for (const json& r : c["rows"])
    if (r["label"] == label) return &r;
  return nullptr;
}

// Software float against the double oracle on the small sphere: float rounding only,
// far above the 8-bit step (48 dB) and the check default (50 dB).
constexpr double kSoftwareVsOracleMinDb = 80.0;

TEST(CliBench, QuickWritesWellFormedTablesAndPlots) {
  TempDir dir;
  const std::string out = (dir / "bench").string();
  const CliResult r =
      runPhongdiff("bench '" + sphereScene() + "' --quick --shaders phong " +
                   "--size 64x48 --frames 3 --warmup 1 --threads 2 --out '" + out + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("[1/"), std::string::npos) << "a progress line per row: " << r.err;
  const json j = json::parse(slurp(dir / "bench" / "bench.json"));
  EXPECT_EQ(j["threads"], 2);
  EXPECT_FALSE(j["machine"]["cpu"].get<std::string>().empty());
  ASSERT_EQ(j["cases"].size(), 1u);
  const json& c = j["cases"][0];
  EXPECT_EQ(c["width"], 64);
  EXPECT_EQ(c["height"], 48);
  EXPECT_EQ(c["triangles"], 2 * 16 * 9);  // uv_sphere rings 10, segments 16
  for (const json& row : c["rows"]) {
    ASSERT_FALSE(row.contains("error")) << row.dump();
    EXPECT_GT(row["times"]["median_ms"].get<double>(), 0.0) << row["label"];
    EXPECT_GE(row["times"]["iqr_ms"].get<double>(), 0.0) << row["label"];
    EXPECT_LE(row["times"]["min_ms"].get<double>(), row["times"]["median_ms"].get<double>());
    EXPECT_GT(row["peak_rss_bytes"].get<double>(), 0.0);
  }
  const json* oracle = rowLabelled(c, "oracle 2t");
  const json* software = rowLabelled(c, "software 2t");
  const json* llvmpipe = rowLabelled(c, "gl llvmpipe 2t");
  ASSERT_TRUE(oracle && software && llvmpipe) << c.dump();
  // The oracle is not compared with itself (null), nor llvmpipe with itself.
  EXPECT_TRUE((*oracle)["vs_oracle"].is_null());
  EXPECT_TRUE((*llvmpipe)["vs_llvmpipe"].is_null());
  EXPECT_FALSE((*oracle)["vs_llvmpipe"].is_null());
  EXPECT_EQ((*llvmpipe)["time_vs_llvmpipe"].get<double>(), 1.0);
  const json& sw = (*software)["vs_oracle"];
  ASSERT_FALSE(sw["psnr_db"].is_null());  // float and double differ somewhere
  EXPECT_GT(sw["psnr_db"].get<double>(), kSoftwareVsOracleMinDb);
  EXPECT_EQ(sw["coverage_mismatch"], 0);  // same coverage rules, float positions in both
  EXPECT_FALSE((*software)["vs_llvmpipe"]["psnr_db"].is_null());

  // CSV: a header and one line per row, every line with the header's field count (no
  // field of this run holds a comma).
  std::istringstream csv(slurp(dir / "bench" / "bench.csv"));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("group,case,shading,", 0), 0u);
  const auto fields = [](const std::string& s) { return std::count(s.begin(), s.end(), ','); };
  std::size_t lines = 0;
  while (std::getline(csv, line)) {
    EXPECT_EQ(fields(line), fields(header)) << line;
    ++lines;
  }
  EXPECT_EQ(lines, c["rows"].size());
  const std::string md = slurp(dir / "bench" / "bench.md");
  EXPECT_NE(md.find("| software 2t |"), std::string::npos) << md;
  EXPECT_NE(md.find("| oracle 2t | "), std::string::npos) << md;

  const bool plots = matplotlibPresent();
  EXPECT_EQ(std::filesystem::exists(dir / "bench" / "speed_vs_error.png"), plots);
  EXPECT_EQ(j["plots"].size(), plots ? 1u : 0u) << "no --scaling: only speed_vs_error";
  EXPECT_EQ(md.find("speed_vs_error.png") != std::string::npos, plots);
}

TEST(CliBench, QuickScalingDrawsTheScalingPlots) {
  if (!matplotlibPresent()) GTEST_SKIP() << "python3-matplotlib is not installed";
  TempDir dir;
  const std::string out = (dir / "bench").string();
  const CliResult r = runPhongdiff(
      "bench --scaling --quick --frames 1 --warmup 0 --threads 1 "
      "--gl-timer none --out '" +
      out + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json j = json::parse(slurp(dir / "bench" / "bench.json"));
  EXPECT_EQ(j["plots"], json({"scaling_triangles.png", "scaling_pixels.png"}));
  EXPECT_TRUE(std::filesystem::exists(dir / "bench" / "scaling_pixels.png"));
  long previous = 0;
  for (const json& c : j["cases"])
    if (c["group"] == "triangles") {
      EXPECT_EQ(c["triangles"].get<long>(), previous == 0 ? 1024 : 4 * previous);
      previous = c["triangles"].get<long>();
    }
}

// Issue 8: a render's peak resident memory stays below mesh + 2 x framebuffer + 64 MiB.
// Measured in the software row's own process (forked after the scene is loaded).
TEST(CliBench, SoftwarePeakMemoryOfTheDefaultSceneIsWithinTheBound) {
  TempDir dir;
  const std::string out = (dir / "bench").string();
  const CliResult r = runPhongdiff(
      "bench default --quick --shaders phong --frames 1 --warmup 0 "
      "--gl-timer none --out '" +
      out + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json j = json::parse(slurp(dir / "bench" / "bench.json"));
  const json& c = j["cases"][0];
  const double bound = c["memory_bound_bytes"].get<double>();
  // The bound itself, from the scene: 512x512 framebuffers of 20 bytes a pixel.
  EXPECT_GT(bound, 2.0 * 512 * 512 * 20 + 64.0 * 1024 * 1024);
  for (const json& row : c["rows"])
    if (row["renderer"] == "software") {
      const double peak = row["peak_rss_bytes"].get<double>();
      EXPECT_GT(peak, 2.0 * 1024 * 1024) << "a measured number";
      EXPECT_LT(peak, bound) << row["label"] << ": " << peak / 1048576 << " MiB";
      EXPECT_TRUE(row["within_memory_bound"].get<bool>());
    }
}

TEST(CliBench, BadArgumentsExitTwoAndWriteNothing) {
  TempDir dir;
  const std::string out = (dir / "bench").string();
  const std::string sphere = "'" + sphereScene() + "' ";
  for (const std::string& args :
       {std::string("--quick"), sphere + "--frames 0", sphere + "--shaders toon",
        sphere + "--threads -1", std::string("'") + (dir / "missing.json").string() + "'",
        sphere + "--gl-timer /nonexistent/timer", sphere + "--size 0x0"}) {
    const CliResult r = runPhongdiff("bench " + args + " --out '" + out + "'");
    EXPECT_EQ(r.exitCode, 2) << args << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
}

}  // namespace
}  // namespace phongdiff::test
