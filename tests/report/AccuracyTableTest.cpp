// The accuracy bounds file: known keys only, the per-scene entry or "default", and each
// bound failing exactly when its figure is beyond it.
#include <gtest/gtest.h>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/report/AccuracyTable.hpp"

namespace phongdiff::report {
namespace {

using nlohmann::json;

TEST(AccuracyBounds, UnknownKeyIsRefusedWithItsPointer) {
  const json bounds = {{"sphere", {{"min_psnr_vs_gl", 60}}}};
  try {
    validateAccuracyBounds(bounds, "b.json");
    FAIL() << "accepted";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "b.json: /sphere/min_psnr_vs_gl: unknown bound");
  }
  EXPECT_THROW(validateAccuracyBounds({{"sphere", {{"min_psnr_vs_gl_db", "60"}}}}, "b.json"),
               core::InputError);
}

TEST(AccuracyBounds, SceneEntryElseDefaultElseNone) {
  const json bounds = {{"sphere", {{"why", "a"}}}, {"default", {{"why", "d"}}}};
  EXPECT_EQ(accuracyBoundFor(bounds, "sphere").at("why"), "a");
  EXPECT_EQ(accuracyBoundFor(bounds, "torus").at("why"), "d");
  EXPECT_TRUE(accuracyBoundFor(json::object(), "torus").empty());
}

TEST(AccuracyBounds, EachBoundFailsOnlyBeyondItsLimit) {
  AccuracyRow r;
  r.name = "s";
  r.swGl.all.coverageMismatch = 3;
  r.swOracle.all.psnrDb = 59.5;
  r.bound = {{"max_coverage_px_vs_gl", 3}, {"min_psnr_vs_oracle_db", 59.5}};
  checkAccuracyBounds(r);
  EXPECT_TRUE(r.failures.empty());
  r.swGl.all.coverageMismatch = 4;
  r.swOracle.all.psnrDb = 59.4;
  r.nonFinite[1] = 2;
  checkAccuracyBounds(r);
  ASSERT_EQ(r.failures.size(), 3u);
  EXPECT_EQ(r.failures[2], "2 non-finite pixels in GL");
  EXPECT_EQ(accuracyBoundText(r.bound), "finite, cov ≤ 3, vs oracle ≥ 59.5");
}

}  // namespace
}  // namespace phongdiff::report
