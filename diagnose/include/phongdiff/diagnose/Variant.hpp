#pragma once
// One explanation diagnose tries: the scene rendered as it should be (`correct`), or with
// one or two mistakes (docs/diagnose.md).
#include <string>
#include <vector>

#include "phongdiff/core/Image.hpp"
#include "phongdiff/diagnose/Mistake.hpp"
#include "phongdiff/scene/RenderOptions.hpp"

namespace phongdiff::diagnose {

class Variant {
 public:
  Variant() = default;  // correct
  explicit Variant(std::vector<Mistake> mistakes);

  const std::vector<Mistake>& mistakes() const { return mistakes_; }
  bool isCorrect() const { return mistakes_.empty(); }
  int complexity() const { return static_cast<int>(mistakes_.size()); }
  // "correct", "painter", "mirror_x+painter" (the mistakes in vocabulary order).
  std::string name() const;
  // "the scene as it should be", "the scene mirrored horizontally and drawn in ...".
  std::string phrase() const;

  // The render options of this variant's render, from those of `correct`.
  scene::RenderOptions renderOptions(const scene::RenderOptions& correct) const;
  bool flipsNormals() const;
  // Names the render this variant starts from: variants that differ only in image
  // mistakes share one render.
  std::string renderKey() const;
  // Applies the image mistakes (and the 8-bit writer: saturate, or wrap) to its render.
  void applyImageMistakes(core::Image& render) const;

  bool has(Mistake m) const;

 private:
  std::vector<Mistake> mistakes_;
};

}  // namespace phongdiff::diagnose
