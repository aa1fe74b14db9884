#pragma once
// `phongdiff explain --image`: which renderer's value the user's pixel equals, or, when
// none, which single term's removal brings the model's sum closest to it (docs/explain.md).
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "phongdiff/scene/PixelExplanation.hpp"

namespace phongdiff::report {

struct UserPixel {
  std::string file;
  std::array<float, 4> value{0, 0, 0, 0};
  bool eightBit = true;  // PNG: equal within 1/255; EXR: bit for bit
};

// One way of leaving a term out: ambient, all diffuse, all specular, or one light's.
struct TermRemoval {
  std::string renderer;
  std::string without;    // "ambient", "diffuse", "specular", "light 1 diffuse", ...
  glm::dvec3 value{0.0};  // the clamped colour without it
  double distance = 0.0;  // max over R, G, B of |user - value|
};

struct PixelMatch {
  UserPixel user;
  double tolerance = 0.0;              // 1/255 or 0
  std::vector<std::string> equalTo;    // renderers whose value the pixel equals
  std::vector<double> distances;       // per renderer of the explanation, max |user - value|
  std::optional<TermRemoval> closest;  // when equalTo is empty: the best single removal
};

// Renderers not covered at the pixel are compared by their background value; term
// removals use each covered renderer's terms (phong and flat at the pixel or centroid;
// gouraud at its vertices, then mixed with the barycentrics).
PixelMatch matchUserPixel(const UserPixel& user,
                          const std::vector<scene::RendererExplanation>& renderers);

}  // namespace phongdiff::report
