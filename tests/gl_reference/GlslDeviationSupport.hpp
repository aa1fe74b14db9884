#pragma once
// Shared by the GlslDeviation*Test.cpp files (docs/accuracy.md, appendix A): error statistics
// in float ulps and relative terms, reproducible samples, and running a measurement on
// softpipe in a child process (Mesa picks the gallium driver once per process).
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "phongdiff/gl_reference/GlProbe.hpp"

namespace phongdiff::gl_reference::deviation {

// Distance in float ulps between two finite floats (0 and -0 are 0 apart).
inline double ulpDistance(float a, float b) {
  const auto ordered = [](float f) {
    const auto i = static_cast<std::int64_t>(std::bit_cast<std::int32_t>(f));
    return i < 0 ? std::int64_t{std::numeric_limits<std::int32_t>::min()} - i : i;
  };
  return std::fabs(static_cast<double>(ordered(a) - ordered(b)));
}

// Error in ulps of the float at `exact` (double): |got - exact| / ulp(float(exact)).
inline double ulpError(float got, double exact) {
  const float rounded = static_cast<float>(exact);
  const float up = std::nextafter(std::fabs(rounded), std::numeric_limits<float>::infinity());
  const double ulp = static_cast<double>(up) - std::fabs(static_cast<double>(rounded));
  return std::fabs(static_cast<double>(got) - exact) / ulp;
}

struct ErrorStats {
  double maxAbs = 0.0;      // max |got - exact|
  double maxRel = 0.0;      // max |got - exact| / |exact| over exact >= FLT_MIN
  double maxUlp = 0.0;      // max ulpError over exact >= FLT_MIN
  double notRounded = 0.0;  // count of results that differ from float(exact)
  double count = 0.0;

  void add(float got, double exact) {
    const double err = std::fabs(static_cast<double>(got) - exact);
    maxAbs = std::max(maxAbs, err);
    if (std::fabs(exact) >= std::numeric_limits<float>::min()) {
      maxRel = std::max(maxRel, err / std::fabs(exact));
      maxUlp = std::max(maxUlp, ulpError(got, exact));
    }
    if (got != static_cast<float>(exact)) notRounded += 1.0;
    count += 1.0;
  }
  std::vector<double> values() const { return {maxAbs, maxRel, maxUlp, notRounded, count}; }
  static ErrorStats from(const std::vector<double>& v, std::size_t at) {
    return {v.at(at), v.at(at + 1), v.at(at + 2), v.at(at + 3), v.at(at + 4)};
  }
};

inline float floatFromBits(std::uint32_t bits) {
  return std::bit_cast<float>(bits);
}

using Measure = std::function<std::vector<double>(GlProbe&)>;

// Runs `measure` on a softpipe GlProbe in a fresh process (gtest's threadsafe death
// test re-executes this test alone) and returns its numbers, bit for bit, through a
// file named after `tag`. The calling test must not have made an llvmpipe context.
inline std::vector<double> measureOnSoftpipe(const std::string& tag, const Measure& measure) {
  const std::string path = testing::TempDir() + "phongdiff_glsl_deviation_" + tag + ".txt";
  std::remove(path.c_str());
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        GlProbe probe(GlBackend::Softpipe);
        const std::vector<double> values = measure(probe);
        std::ofstream out(path);
        for (double v : values) out << std::bit_cast<std::uint64_t>(v) << '\n';
        out.close();
        std::exit(out ? 0 : 1);
      },
      testing::ExitedWithCode(0), "");
  std::vector<double> values;
  std::ifstream in(path);
  for (std::uint64_t bits = 0; in >> bits;) values.push_back(std::bit_cast<double>(bits));
  std::remove(path.c_str());
  return values;
}

}  // namespace phongdiff::gl_reference::deviation
