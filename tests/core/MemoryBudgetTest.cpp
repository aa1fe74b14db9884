#include "phongdiff/core/MemoryBudget.hpp"

#include <cstdint>
#include <limits>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::core {
namespace {

using ::testing::HasSubstr;

TEST(MemoryBudget, ParsesSizesWithUnits) {
  EXPECT_EQ(parseBytes("512"), 512u);
  EXPECT_EQ(parseBytes("512M"), 512ull << 20);
  EXPECT_EQ(parseBytes("4G"), 4ull << 30);
  EXPECT_EQ(parseBytes("1.5GiB"), 3ull << 29);
}

TEST(MemoryBudget, RefusesWhatIsNotASize) {
  EXPECT_EQ(parseBytes(""), 0u);
  EXPECT_EQ(parseBytes("lots"), 0u);
  EXPECT_EQ(parseBytes("-1G"), 0u);
}

TEST(MemoryBudget, ProductSaturatesInsteadOfWrapping) {
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  EXPECT_EQ(MemoryBudget::product(1ull << 40, 1ull << 40), kMax);
  EXPECT_EQ(MemoryBudget::product(3, 5, 7), 105u);
  EXPECT_EQ(MemoryBudget::product(0, kMax, kMax), 0u);
}

TEST(MemoryBudget, RequireAboveTheLimitIsAnInputErrorNamingWhatAndFile) {
  const std::uint64_t before = MemoryBudget::limit();
  MemoryBudget::setLimit(1000);
  EXPECT_NO_THROW(MemoryBudget::require(1000, "a render"));
  try {
    MemoryBudget::require(1001, "a render", "scene.json", "/mesh");
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("scene.json: /mesh: needs"));
    EXPECT_THAT(e.what(), HasSubstr("for a render"));
  }
  MemoryBudget::setLimit(before);
}

// The library names no command-line flag: the refusal names the option that raises the
// limit only as the front end calls it (the CLI's --max-memory).
TEST(MemoryBudget, ARefusalNamesTheFrontEndsOptionOnlyWhenOneIsSet) {
  const auto refusal = [](std::uint64_t bytes) -> std::string {
    try {
      MemoryBudget::require(bytes, "a test");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  MemoryBudget::setLimit(100);
  EXPECT_EQ(refusal(100), "");  // at the limit: allowed
  EXPECT_EQ(refusal(101), "needs 101 B for a test, above the memory limit of 100 B");
  MemoryBudget::setLimitOption("--max-memory");
  EXPECT_EQ(refusal(101), "needs 101 B for a test, above the memory limit of 100 B (--max-memory)");
  MemoryBudget::setLimitOption("");
  MemoryBudget::setLimit(0);
  EXPECT_EQ(refusal(1000), "");  // the default: a quarter of physical memory
}

TEST(MemoryBudget, FormatsBytesInBinaryUnits) {
  EXPECT_EQ(formatBytes(512), "512 B");
  EXPECT_THAT(formatBytes(3ull << 30), HasSubstr("GiB"));
}

}  // namespace
}  // namespace phongdiff::core
