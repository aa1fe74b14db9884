// Replays every fuzz target's seed corpus (fuzz/corpus/<target>/) and every saved
// fuzzer finding (tests/fuzz_regressions/<target>/) through the target's own input
// handling, in the normal and the sanitizer builds: a finding must now be refused with
// InputError or accepted with its promises kept (scenes render finite); a seed must
// be accepted.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "FuzzInputs.hpp"

namespace phongdiff::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = PHONGDIFF_SOURCE_DIR;

class FuzzEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { setUpFuzzing(); }
};
const auto* const kEnvironment = ::testing::AddGlobalTestEnvironment(new FuzzEnvironment);

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::uint8_t> bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The outcome, or a test failure naming the file when anything but InputError escaped.
std::optional<Outcome> replay(const Target& target, const fs::path& file) {
  const std::vector<std::uint8_t> bytes = bytesOf(file);
  try {
    return target.run(bytes);
  } catch (const std::exception& e) {
    ADD_FAILURE() << file << ": " << e.what();
  } catch (...) {
    ADD_FAILURE() << file << ": a non-standard exception";
  }
  return std::nullopt;
}

class FuzzReplay : public ::testing::TestWithParam<Target> {};

}  // namespace

// Test parameters print as their target's name.
void PrintTo(const Target& target, std::ostream* os) {
  *os << target.name;
}

namespace {

TEST_P(FuzzReplay, EverySeedIsAcceptedWithItsPromisesKept) {
  const std::vector<fs::path> seeds = filesIn(kSource / "fuzz" / "corpus" / GetParam().name);
  ASSERT_FALSE(seeds.empty()) << "no seed corpus for " << GetParam().name;
  for (const fs::path& seed : seeds)
    EXPECT_EQ(replay(GetParam(), seed), Outcome::kAccepted) << seed << " was refused";
}

TEST_P(FuzzReplay, EveryFindingIsRefusedOrAcceptedWithItsPromisesKept) {
  const std::vector<fs::path> findings =
      filesIn(kSource / "tests" / "fuzz_regressions" / GetParam().name);
  if (findings.empty()) GTEST_SKIP() << "no findings saved for " << GetParam().name;
  for (const fs::path& finding : findings)
    EXPECT_TRUE(replay(GetParam(), finding).has_value()) << finding;
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay, ::testing::ValuesIn(allTargets()),
                         [](const auto& info) { return info.param.name; });

TEST(FuzzTargets, EveryCorpusDirectoryBelongsToATarget) {
  std::vector<std::string> names;
  for (const Target& t : allTargets()) names.push_back(t.name);
  for (const auto& dir : {kSource / "fuzz" / "corpus", kSource / "tests" / "fuzz_regressions"}) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (!e.is_directory()) continue;
      EXPECT_NE(std::find(names.begin(), names.end(), e.path().filename().string()), names.end())
          << e.path() << " is replayed by no target";
    }
  }
}

}  // namespace
}  // namespace phongdiff::fuzz
