#pragma once
// The explanations diagnose tries, in vocabulary order (docs/diagnose.md): `correct`, every
// mistake alone, then the pairs that cost no extra render: an image mistake (mirror_x,
// flip_y, swap_rb, gamma) with any other mistake.
#include <vector>

#include "phongdiff/diagnose/Variant.hpp"

namespace phongdiff::diagnose {

class VariantSet {
 public:
  // The standard set. `correct` comes first.
  static VariantSet standard();
  // Exactly these (tests); `correct` is put first when it is missing.
  explicit VariantSet(std::vector<Variant> variants);

  const std::vector<Variant>& variants() const { return variants_; }

 private:
  std::vector<Variant> variants_;
};

}  // namespace phongdiff::diagnose
