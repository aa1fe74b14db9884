// Tolerance: its JSON form (every field, refusals naming the key) and the presets.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/report/Tolerance.hpp"

namespace phongdiff::report {
namespace {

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
  EXPECT_NE(refusal(json{{"bad_threshold", -1}}).find(": bad_threshold: "), std::string::npos);
  EXPECT_NE(refusal(json{{"max_bad_pixels", -1}}).find(": max_bad_pixels: "), std::string::npos);
  EXPECT_NE(refusal(json{{"min_psnr_db", -3}}).find(": min_psnr_db: "), std::string::npos);
}

TEST(Tolerance, RefusesNonFiniteNumbers) {
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    EXPECT_NE(refusal(json{{"hardfail", bad}}).find(": hardfail: expected a finite number"),
              std::string::npos);
    EXPECT_NE(refusal(json{{"min_psnr_db", bad}}).find(": min_psnr_db: "), std::string::npos);
  }
}

TEST(Tolerance, RefusesFailpercentOutsideZeroToHundred) {
  EXPECT_EQ(refusal(json{{"failpercent", 100.5}}),
            "suite.json: /cases/0/tolerance: failpercent: expected a finite number in [0, 100], "
            "got 100.5");
  EXPECT_NE(refusal(json{{"warnpercent", -1}}).find(": warnpercent: "), std::string::npos);
  EXPECT_EQ(refusal(json{{"failpercent", 100}}), "");
  EXPECT_EQ(refusal(json{{"failpercent", 0}}), "");
}

TEST(Tolerance, RefusesCoverageFractionAboveOne) {
  EXPECT_NE(refusal(json{{"max_coverage_mismatch", 1.5}}).find("in [0, 1]"), std::string::npos);
}

TEST(Tolerance, RefusesNonIntegerCountsAndRadii) {
  EXPECT_NE(refusal(json{{"position_radius", 1.5}}).find(": position_radius: expected an integer"),
            std::string::npos);
  EXPECT_NE(refusal(json{{"max_bad_pixels", "3"}}).find(": max_bad_pixels: expected an integer"),
            std::string::npos);
  EXPECT_NE(refusal(json{{"edge_tolerance_px", 65}}).find("[0, 64]"), std::string::npos);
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
    EXPECT_NE(refusal(json{{key, number(r.lo - 1)}}).find(std::string(": ") + key + ": expected "),
              std::string::npos)
        << key;
    if (r.hi < 1e300) {
      EXPECT_EQ(refusal(json{{key, number(r.hi)}}), "") << key;
      EXPECT_NE(refusal(json{{key, number(r.hi + 1)}}).find(r.text), std::string::npos) << key;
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
  EXPECT_NE(refusal(json{{"preset", "nope"}}).find(": preset: unknown preset 'nope'"),
            std::string::npos);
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
