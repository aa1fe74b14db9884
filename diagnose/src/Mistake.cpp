#include "phongdiff/diagnose/Mistake.hpp"

#include <array>

namespace phongdiff::diagnose {

namespace {

struct MistakeWords {
  Mistake mistake;
  const char* name;
  const char* phrase;
  bool image;
};

constexpr std::array<MistakeWords, 16> kWords = {{
    {Mistake::MirrorX, "mirror_x", "mirrored horizontally", true},
    {Mistake::FlipY, "flip_y", "upside down", true},
    {Mistake::Painter, "painter", "drawn in painter's order instead of with a z-buffer", false},
    {Mistake::Affine, "affine", "with screen-space (affine) interpolation", false},
    {Mistake::Unclamped, "unclamped", "with colours not clamped before interpolation", false},
    {Mistake::Wrap, "wrap", "with 8-bit values that wrap around instead of saturating", false},
    {Mistake::PerFaceLighting, "per_face_lighting", "lit once per triangle (face normals)", false},
    {Mistake::OtherShading, "other_shading", "shaded with the other method (Gouraud/Phong)", false},
    {Mistake::NoAmbient, "no_ambient", "without the ambient term", false},
    {Mistake::NoDiffuse, "no_diffuse", "without the diffuse term", false},
    {Mistake::NoSpecular, "no_specular", "without the specular term", false},
    {Mistake::SpecularNoGate, "specular_no_gate", "with specular also where N.L <= 0", false},
    {Mistake::Blinn, "blinn", "with Blinn's half-vector specular", false},
    {Mistake::NormalsFlipped, "normals_flipped", "with the normals flipped", false},
    {Mistake::SwapRb, "swap_rb", "written as BGR instead of RGB", true},
    {Mistake::Gamma, "gamma", "sRGB-encoded", true},
}};

const MistakeWords& wordsOf(Mistake m) {
  for (const MistakeWords& w : kWords)
    if (w.mistake == m) return w;
  return kWords[0];  // unreachable: every enumerator is in the table
}

}  // namespace

bool isImageMistake(Mistake m) {
  return wordsOf(m).image;
}

const std::vector<Mistake>& allMistakes() {
  static const std::vector<Mistake> kAll = [] {
    std::vector<Mistake> v;
    for (const MistakeWords& w : kWords) v.push_back(w.mistake);
    return v;
  }();
  return kAll;
}

std::string mistakeName(Mistake m) {
  return wordsOf(m).name;
}

std::string mistakePhrase(Mistake m) {
  return wordsOf(m).phrase;
}

std::optional<Mistake> mistakeFromName(const std::string& name) {
  for (const MistakeWords& w : kWords)
    if (name == w.name) return w.mistake;
  return std::nullopt;
}

}  // namespace phongdiff::diagnose
