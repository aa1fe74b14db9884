// Tolerance: its JSON form (every field, refusals naming the key) and the presets.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/report/Tolerance.hpp"

namespace phongdiff::report {
namespace {
using ::testing::HasSubstr;

using nlohmann::json;

// The message of the InputError that fromJson(j) throws, or "" when it does not.
std::string refusal(const json& j) {
  try {
    Tolerance::fromJson(j, "suite.json: /cases/0/tolerance");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

Tolerance everyFieldSet() {
  Tolerance t;
  t.preset = "piglit";
  t.fail = 0.01;
  t.failpercent = 2.5;
  t.hardfail = 0.2;
  t.warn = 0.005;
  t.warnpercent = 7;
  t.maxBadPixels = 12;
  t.badThreshold = 0.03;
  t.positionRadius = 2;
  t.positionThreshold = 0.04;
  t.minPsnrDb = 45.5;
  t.maxError = 0.3;
  t.maxCoverageMismatch = 0.002;
  t.edgeTolerancePx = 3;
  return t;
}

TEST(Tolerance, JsonRoundTripKeepsEveryField) {
  const Tolerance t = everyFieldSet();
  const json j = t.toJson();
  EXPECT_EQ(j.size(), 14u);
  // "preset" is the base the other keys override: piglit's fields are all replaced.
  const Tolerance back = Tolerance::fromJson(j, "here");
  EXPECT_EQ(back.toJson(), j);
  EXPECT_EQ(back.preset, "piglit");
  EXPECT_EQ(*back.fail, 0.01);
  EXPECT_EQ(back.failpercent, 2.5);
  EXPECT_EQ(*back.maxBadPixels, 12);
  EXPECT_EQ(*back.positionRadius, 2);
  EXPECT_EQ(back.edgeTolerancePx, 3);
}

TEST(Tolerance, UnsetLimitsAreNullAndReadBackUnset) {
  const json j = Tolerance{}.toJson();
  for (const char* key : {"preset", "fail", "hardfail", "warn", "max_bad_pixels", "position_radius",
                          "min_psnr_db", "max_error", "max_coverage_mismatch"})
    EXPECT_TRUE(j.at(key).is_null()) << key;
  const Tolerance back = Tolerance::fromJson(j, "here");
  EXPECT_FALSE(back.fail || back.hardfail || back.warn || back.maxBadPixels ||
               back.positionRadius || back.minPsnrDb || back.maxError || back.maxCoverageMismatch);
  EXPECT_EQ(back.preset, "");
}

TEST(Tolerance, NullOverridesAPresetLimit) {
  const Tolerance t = Tolerance::fromJson(json{{"preset", "piglit"}, {"hardfail", nullptr}}, "x");
  EXPECT_FALSE(t.hardfail);
  EXPECT_EQ(*t.fail, 3.0 / 256.0);
}

TEST(Tolerance, RefusesAnUnknownKeyNamingIt) {
  const std::string m = refusal(json{{"fial", 0.1}});
  EXPECT_EQ(m.rfind("suite.json: /cases/0/tolerance: fial: unknown key (expected preset, ", 0), 0u)
      << m;
}

TEST(Tolerance, RefusesANegativeNumberNamingTheKey) {
  EXPECT_EQ(refusal(json{{"fail", -0.5}}),
            "suite.json: /cases/0/tolerance: fail: expected a finite number >= 0, got -0.5");
  EXPECT_THAT(refusal(json{{"bad_threshold", -1}}), HasSubstr(": bad_threshold: "));
  EXPECT_THAT(refusal(json{{"max_bad_pixels", -1}}), HasSubstr(": max_bad_pixels: "));
  EXPECT_THAT(refusal(json{{"min_psnr_db", -3}}), HasSubstr(": min_psnr_db: "));
}

TEST(Tolerance, RefusesNonFiniteNumbers) {
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_THAT(refusal(json{{"hardfail", bad}}),
                HasSubstr(": hardfail: expected a finite number"));
    EXPECT_THAT(refusal(json{{"min_psnr_db", bad}}), HasSubstr(": min_psnr_db: "));
  }
}

TEST(Tolerance, RefusesFailpercentOutsideZeroToHundred) {
  EXPECT_EQ(refusal(json{{"failpercent", 100.5}}),
            "suite.json: /cases/0/tolerance: failpercent: expected a finite number in [0, 100], "
            "got 100.5");
  EXPECT_THAT(refusal(json{{"warnpercent", -1}}), HasSubstr(": warnpercent: "));
  EXPECT_EQ(refusal(json{{"failpercent", 100}}), "");
  EXPECT_EQ(refusal(json{{"failpercent", 0}}), "");
}

TEST(Tolerance, RefusesCoverageFractionAboveOne) {
  EXPECT_THAT(refusal(json{{"max_coverage_mismatch", 1.5}}), HasSubstr("in [0, 1]"));
}

TEST(Tolerance, RefusesNonIntegerCountsAndRadii) {
  EXPECT_THAT(refusal(json{{"position_radius", 1.5}}),
              HasSubstr(": position_radius: expected an integer"));
  EXPECT_THAT(refusal(json{{"max_bad_pixels", "3"}}),
              HasSubstr(": max_bad_pixels: expected an integer"));
  EXPECT_THAT(refusal(json{{"edge_tolerance_px", 65}}), HasSubstr("[0, 64]"));
}

// The command line checks its options against toleranceRange too: every field has one,
// and each range's bounds are what fromJson accepts and its first refusal outside them.
TEST(Tolerance, EveryFieldHasOneRangeThatFromJsonEnforces) {
  const json fields = everyFieldSet().toJson();
  for (const auto& field : fields.items()) {
    const std::string& key = field.key();
    if (key == "preset") continue;
    const ToleranceRange& r = toleranceRange(key);
    // An integer field is given integers (everyFieldSet sets every field, so its type shows).
    const auto number = [&](double x) {
      return field.value().is_number_integer() ? json(static_cast<long long>(x)) : json(x);
    };
    EXPECT_EQ(refusal(json{{key, number(r.lo)}}), "") << key;
    EXPECT_THAT(refusal(json{{key, number(r.lo - 1)}}),
                HasSubstr(std::string(": ") + key + ": expected "))
        << key;
    if (r.hi < 1e300) {
      EXPECT_EQ(refusal(json{{key, number(r.hi)}}), "") << key;
      EXPECT_THAT(refusal(json{{key, number(r.hi + 1)}}), HasSubstr(r.text)) << key;
    }
  }
  EXPECT_THROW(toleranceRange("nope"), std::out_of_range);
}

TEST(Tolerance, RefusesAWrongTypeAndAnUnknownPreset) {
  EXPECT_EQ(refusal(json::array()).rfind("suite.json: /cases/0/tolerance: expected a preset", 0),
            0u);
  EXPECT_EQ(refusal(json("nope")),
            "suite.json: /cases/0/tolerance: unknown preset 'nope' (expected exact, piglit, "
            "blender or deqp)");
  EXPECT_THAT(refusal(json{{"preset", "nope"}}), HasSubstr(": preset: unknown preset 'nope'"));
  EXPECT_THROW(presetTolerance("nope"), core::InputError);
}

TEST(Tolerance, PresetByNameEqualsPresetTolerance) {
  for (const std::string& name : presetNames())
    EXPECT_EQ(Tolerance::fromJson(json(name), "x").toJson(), presetTolerance(name).toJson())
        << name;
}

TEST(Tolerance, PresetIsABaseThatKeysOverride) {
  const Tolerance t = Tolerance::fromJson(json{{"preset", "blender"}, {"failpercent", 2}}, "x");
  EXPECT_EQ(t.preset, "blender");
  EXPECT_EQ(*t.fail, 0.016);
  EXPECT_EQ(t.failpercent, 2.0);
}

// The presets' values, as docs/verdicts.md gives them with their origin.
TEST(Tolerance, PresetValues) {
  EXPECT_EQ(presetNames(), (std::vector<std::string>{"exact", "piglit", "blender", "deqp"}));
  const Tolerance exact = presetTolerance("exact");
  EXPECT_EQ(*exact.hardfail, 0.0);
  EXPECT_EQ(*exact.maxCoverageMismatch, 0.0);
  EXPECT_FALSE(exact.fail);
  const Tolerance piglit = presetTolerance("piglit");
  EXPECT_EQ(*piglit.fail, 0.01171875);  // 3 / 2^8
  EXPECT_EQ(piglit.failpercent, 0.0);
  EXPECT_EQ(*piglit.hardfail, 0.01171875);
  const Tolerance blender = presetTolerance("blender");
  EXPECT_EQ(*blender.fail, 0.016);
  EXPECT_EQ(blender.failpercent, 1.0);
  EXPECT_FALSE(blender.hardfail);
  const Tolerance deqp = presetTolerance("deqp");
  EXPECT_EQ(*deqp.positionRadius, 1);
  EXPECT_EQ(deqp.positionThreshold, 0.05);
  for (const std::string& name : presetNames()) EXPECT_EQ(presetTolerance(name).preset, name);
}

}  // namespace
}  // namespace phongdiff::report
