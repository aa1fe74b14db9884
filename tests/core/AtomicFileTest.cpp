#include "phongdiff/core/AtomicFile.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::core {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string contents(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("phongdiff-atomic-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int entries() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++n;
    return n;
  }
  fs::path dir_;
};

TEST_F(AtomicFileTest, WritesTheWholeText) {
  writeTextFileAtomic((dir_ / "a.json").string(), "{\"x\": 1}\n");
  EXPECT_EQ(contents(dir_ / "a.json"), "{\"x\": 1}\n");
  EXPECT_EQ(entries(), 1);  // no temporary file left beside it
}

TEST_F(AtomicFileTest, AFailingWriterLeavesTheOldFileAndNoTemporary) {
  writeTextFileAtomic((dir_ / "a.txt").string(), "old");
  EXPECT_THROW(writeAtomic((dir_ / "a.txt").string(),
                           [](const std::string& temp) {
                             std::ofstream(temp) << "half";
                             throw std::runtime_error("encoder failed");
                           }),
               std::runtime_error);
  EXPECT_EQ(contents(dir_ / "a.txt"), "old");
  EXPECT_EQ(entries(), 1);
}

TEST_F(AtomicFileTest, TheTemporaryKeepsTheTargetsExtension) {
  std::string seen;
  writeAtomic((dir_ / "b.png").string(), [&seen](const std::string& temp) {
    seen = temp;
    std::ofstream(temp) << "x";
  });
  EXPECT_EQ(fs::path(seen).extension(), ".png");
  EXPECT_EQ(fs::path(seen).parent_path(), dir_);
}

TEST_F(AtomicFileTest, AnUnwritablePlaceIsAnInputErrorNamingThePath) {
  const std::string path = (dir_ / "missing" / "a.txt").string();
  try {
    writeTextFileAtomic(path, "x");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
}

}  // namespace
}  // namespace phongdiff::core
