// A non-finite pixel in a render is our bug, refused before anything hands it on.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "phongdiff/compare/NonFinite.hpp"

namespace phongdiff::compare {
namespace {

TEST(NonFinite, CountsPixelsWithANanOrInfiniteChannelAndRefusesThem) {
  core::Image image(4, 2);
  for (float& v : image.rgba) v = 0.5f;
  EXPECT_EQ(countNonFinitePixels(image), 0);
  EXPECT_NO_THROW(refuseNonFinite(image, "software float"));
  image.pixel(1, 0)[2] = std::numeric_limits<float>::quiet_NaN();
  image.pixel(3, 1)[3] = std::numeric_limits<float>::infinity();
  image.pixel(3, 1)[0] = -std::numeric_limits<float>::infinity();  // the same pixel again
  EXPECT_EQ(countNonFinitePixels(image), 2);
  try {
    refuseNonFinite(image, "software float");
    FAIL() << "accepted";
  } catch (const std::logic_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "software float wrote 2 non-finite pixels for a scene the loader accepted");
  }
}

}  // namespace
}  // namespace phongdiff::compare
