#pragma once
// The vocabulary of `phongdiff diagnose` (docs/diagnose.md): common implementation
// mistakes of a course-style Phong renderer, each one a fixed name.
#include <optional>
#include <string>
#include <vector>

namespace phongdiff::diagnose {

// In the order docs/diagnose.md lists them; ties in the ranking keep this order.
enum class Mistake {
  MirrorX,          // image mirrored left-right
  FlipY,            // image upside down (row 0 at the bottom)
  Painter,          // painter's order (scene::painterOrder) instead of a z-buffer
  Affine,           // screen-space (affine) interpolation of the varyings
  Unclamped,        // I not clamped before interpolation; the writer saturates
  Wrap,             // I not clamped, the 8-bit value wraps around (mod 256)
  PerFaceLighting,  // lighting once per triangle (centroid, face normal)
  OtherShading,     // Gouraud for Phong, Phong for Gouraud (Gouraud for flat)
  NoAmbient,
  NoDiffuse,
  NoSpecular,
  SpecularNoGate,  // specular also where N.L <= 0
  Blinn,           // half-vector specular N.H instead of R.V
  NormalsFlipped,  // vertex normals (and faces) pointing inwards
  SwapRb,          // RGB written as BGR
  Gamma,           // sRGB-encoded output
};

// Whether the mistake happens after shading, to the image (its pixels or their values):
// such mistakes combine with any other into a pair at the cost of one image pass.
bool isImageMistake(Mistake m);

const std::vector<Mistake>& allMistakes();
std::string mistakeName(Mistake m);  // "mirror_x"
// As the one-line explanation says it: "the scene mirrored horizontally".
std::string mistakePhrase(Mistake m);
std::optional<Mistake> mistakeFromName(const std::string& name);

}  // namespace phongdiff::diagnose
