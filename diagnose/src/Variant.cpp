#include "phongdiff/diagnose/Variant.hpp"

#include <algorithm>

#include "phongdiff/diagnose/ImageMistakes.hpp"

namespace phongdiff::diagnose {

Variant::Variant(std::vector<Mistake> mistakes) : mistakes_(std::move(mistakes)) {
  std::sort(mistakes_.begin(), mistakes_.end());
  mistakes_.erase(std::unique(mistakes_.begin(), mistakes_.end()), mistakes_.end());
}

bool Variant::has(Mistake m) const {
  return std::find(mistakes_.begin(), mistakes_.end(), m) != mistakes_.end();
}

std::string Variant::name() const {
  if (mistakes_.empty()) return "correct";
  std::string out;
  for (const Mistake m : mistakes_) {
    if (!out.empty()) out += '+';
    out += mistakeName(m);
  }
  return out;
}

std::string Variant::phrase() const {
  if (mistakes_.empty()) return "the scene as it should be";
  std::string out = "the scene";
  for (std::size_t i = 0; i < mistakes_.size(); ++i) {
    out += i == 0 ? " " : " and ";
    out += mistakePhrase(mistakes_[i]);
  }
  return out;
}

scene::RenderOptions Variant::renderOptions(const scene::RenderOptions& correct) const {
  scene::RenderOptions o = correct;
  for (const Mistake m : mistakes_) {
    switch (m) {
      case Mistake::Painter:
        o.visibility = scene::Visibility::Painter;
        break;
      case Mistake::Affine:
        o.interpolation = scene::Interpolation::Affine;
        break;
      case Mistake::Unclamped:
      case Mistake::Wrap:
        o.model.clamp = false;
        break;
      case Mistake::PerFaceLighting:
        o.shading = scene::Shading::Flat;
        break;
      case Mistake::OtherShading:
        o.shading = correct.shading == scene::Shading::Gouraud ? scene::Shading::Phong
                                                               : scene::Shading::Gouraud;
        break;
      case Mistake::NoAmbient:
        o.terms.ambient = false;
        break;
      case Mistake::NoDiffuse:
        o.terms.diffuse = false;
        break;
      case Mistake::NoSpecular:
        o.terms.specular = false;
        break;
      case Mistake::SpecularNoGate:
        o.model.specularGate = false;
        break;
      case Mistake::Blinn:
        o.model.specular = scene::Specular::HalfVector;
        break;
      case Mistake::MirrorX:
      case Mistake::FlipY:
      case Mistake::NormalsFlipped:
      case Mistake::SwapRb:
      case Mistake::Gamma:
        break;  // not a render option
    }
  }
  return o;
}

bool Variant::flipsNormals() const {
  return has(Mistake::NormalsFlipped);
}

std::string Variant::renderKey() const {
  std::vector<Mistake> renderMistakes;
  for (const Mistake m : mistakes_)
    if (!isImageMistake(m)) renderMistakes.push_back(m);
  return Variant(renderMistakes).name();
}

void Variant::applyImageMistakes(core::Image& render) const {
  // The writer first (it works on the shaded values), then the encoding, the channel
  // order and last where the pixels land.
  if (has(Mistake::Wrap))
    wrapEightBit(render);
  else
    saturate(render);
  if (has(Mistake::Gamma)) gammaEncode(render);
  if (has(Mistake::SwapRb)) swapRb(render);
  if (has(Mistake::MirrorX)) mirrorX(render);
  if (has(Mistake::FlipY)) flipY(render);
}

}  // namespace phongdiff::diagnose
