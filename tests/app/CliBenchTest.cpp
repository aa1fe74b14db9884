// phongdiff bench --quick (docs/performance.md): the three tables are whole and their
// figures make sense, the plots are drawn when matplotlib is there, the memory bound
// holds, and bad arguments exit 2 with nothing written.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "CliRun.hpp"

namespace phongdiff::test {
namespace {
using ::testing::HasSubstr;
using ::testing::Not;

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

// Software float against the double oracle on the default scene: float rounding only, far
// above the 8-bit step (48 dB) and check's default bound (50 dB).
constexpr double kSoftwareVsOracleMinDb = 80.0;

// Commas outside double quotes: the separators of one CSV line.
long csvSeparators(const std::string& line) {
  long n = 0;
  bool quoted = false;
  for (const char ch : line) {
    if (ch == '"') quoted = !quoted;
    if (ch == ',' && !quoted) ++n;
  }
  return n;
}

// One run on the default scene at its own size (512x384) and the quick sweeps, for
// everything bench --quick promises, the memory bound of issue 8 included (one run: each
// row is a process of its own, and CI's time is short).
TEST(CliBench, QuickWritesWellFormedTablesAndPlotsWithinTheMemoryBound) {
  TempDir dir;
  const std::string out = (dir / "bench").string();
  const CliResult r = runPhongdiff(
      "bench default --quick --scaling --shaders phong --frames 2 --warmup 1 --threads 2 --out '" +
      out + "'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("[1/")) << "a progress line per row: " << r.err;
  const json j = json::parse(slurp(dir / "bench" / "bench.json"));
  EXPECT_EQ(j["threads"], 2);
  EXPECT_FALSE(j["machine"]["cpu"].get<std::string>().empty());
  ASSERT_EQ(j["cases"].size(), 5u);  // the scene; triangles 1024, 4096; pixels 64^2, 128^2
  const json& c = j["cases"][0];
  EXPECT_EQ(c["group"], "matrix");
  long previous = 0;
  for (const json& sweep : j["cases"])
    if (sweep["group"] == "triangles") {
      EXPECT_EQ(sweep["triangles"].get<long>(), previous == 0 ? 1024 : 4 * previous);
      previous = sweep["triangles"].get<long>();
    }
  EXPECT_EQ(previous, 4096);
  EXPECT_EQ(c["width"], 512);
  EXPECT_EQ(c["height"], 384);
  EXPECT_GT(c["triangles"].get<long>(), 0);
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
  // The independent GL timer (when built) draws the same picture as phongdiff's GL: its
  // frame is as close to the oracle as llvmpipe's, with no triangle ids.
  if (const json* timer = rowLabelled(c, "gl_frame_timer llvmpipe 2t")) {
    const json& t = (*timer)["vs_oracle"];
    ASSERT_FALSE(t.is_null()) << timer->dump();
    EXPECT_FALSE(t["triangle_ids"].get<bool>());
    EXPECT_EQ(t["coverage_mismatch"], 0);
    EXPECT_GT(t["psnr_db"].get<double>(), kSoftwareVsOracleMinDb);
  }

  // Issue 8: peak resident memory below mesh + 2 x framebuffer + 64 MiB, measured in the
  // software row's own process (forked once the scene is loaded).
  const double bound = c["memory_bound_bytes"].get<double>();
  EXPECT_GT(bound, 2.0 * 512 * 384 * 20 + 64.0 * 1024 * 1024);  // + the mesh
  const double peak = (*software)["peak_rss_bytes"].get<double>();
  EXPECT_GT(peak, 2.0 * 1024 * 1024) << "a measured number";
#if !defined(PHONGDIFF_SANITIZED)  // ASan's shadow memory and quarantine are not the renderer's
  EXPECT_LT(peak, bound) << peak / 1048576 << " MiB";
  EXPECT_TRUE((*software)["within_memory_bound"].get<bool>());
#endif

  // CSV: a header and one line per row with as many fields.
  std::istringstream csv(slurp(dir / "bench" / "bench.csv"));
  std::string header, line;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("group,case,shading,", 0), 0u);
  std::size_t lines = 0;
  while (std::getline(csv, line)) {
    EXPECT_EQ(csvSeparators(line), csvSeparators(header)) << line;
    ++lines;
  }
  std::size_t rows = 0;
  for (const json& each : j["cases"]) rows += each["rows"].size();
  EXPECT_EQ(lines, rows);
  const std::string md = slurp(dir / "bench" / "bench.md");
  EXPECT_THAT(md, HasSubstr("| software 2t |")) << md;
  EXPECT_THAT(md, HasSubstr("| oracle 2t | ")) << md;

  if (matplotlibPresent()) {
    EXPECT_EQ(j["plots"],
              json({"speed_vs_error.png", "scaling_triangles.png", "scaling_pixels.png"}));
    for (const char* png : {"speed_vs_error.png", "scaling_triangles.png", "scaling_pixels.png"})
      EXPECT_GT(std::filesystem::file_size(dir / "bench" / png), 10000u) << png;
    EXPECT_THAT(md, HasSubstr("![speed_vs_error.png](speed_vs_error.png)"));
  } else {  // the tables all the same, no plot and no link to one
    EXPECT_TRUE(j["plots"].empty());
    EXPECT_FALSE(std::filesystem::exists(dir / "bench" / "speed_vs_error.png"));
    EXPECT_THAT(md, Not(HasSubstr(".png")));
  }
}

TEST(CliBench, BadArgumentsExitTwoAndWriteNothing) {
  TempDir dir;
  const std::string out = (dir / "bench").string();
  const std::string missing = (dir / "missing.json").string();
  // {scene, the rest}: no scene, a bad frame count, shading, scene file, timer program.
  const std::pair<std::string, const char*> cases[] = {
      {"", "--quick"},
      {sphereScene(), "--frames 0"},
      {sphereScene(), "--shaders toon"},
      {missing, ""},
      {sphereScene(), "--gl-timer /nonexistent/timer"}};
  for (const auto& c : cases) {
    std::string args = "bench ";
    if (!c.first.empty()) args.append("'").append(c.first).append("' ");
    args.append(c.second).append(" --out '").append(out).append("'");
    const CliResult r = runPhongdiff(args);
    EXPECT_EQ(r.exitCode, 2) << args << ": " << r.err;
    EXPECT_EQ(r.errLines(), 1) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
}

}  // namespace
}  // namespace phongdiff::test
