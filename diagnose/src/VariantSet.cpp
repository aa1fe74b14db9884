#include "phongdiff/diagnose/VariantSet.hpp"

#include <algorithm>

namespace phongdiff::diagnose {

VariantSet::VariantSet(std::vector<Variant> variants) : variants_(std::move(variants)) {
  const auto correct = std::find_if(variants_.begin(), variants_.end(),
                                    [](const Variant& v) { return v.isCorrect(); });
  if (correct == variants_.end())
    variants_.insert(variants_.begin(), Variant());
  else
    std::rotate(variants_.begin(), correct, correct + 1);
}

VariantSet VariantSet::standard() {
  std::vector<Variant> v{Variant()};
  const std::vector<Mistake>& all = allMistakes();
  for (const Mistake m : all) v.emplace_back(std::vector<Mistake>{m});
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      const Mistake a = all[i], b = all[j];
      if (!isImageMistake(a) && !isImageMistake(b)) continue;  // would need its own render
      // Wrap is already an 8-bit encoding: gamma on top of it is no one's mistake.
      if ((a == Mistake::Wrap && b == Mistake::Gamma) ||
          (a == Mistake::Gamma && b == Mistake::Wrap))
        continue;
      v.emplace_back(std::vector<Mistake>{a, b});
    }
  return VariantSet(std::move(v));
}

}  // namespace phongdiff::diagnose
