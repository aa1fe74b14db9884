#include "RenderOptionGroup.hpp"

#include "OptionParsing.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"

namespace phongdiff::app {

std::vector<const CLI::Option*> RenderOptionGroup::addTo(CLI::App& cmd, RenderArgs& r) {
  const std::size_t before = cmd.get_options().size();
  cmd.add_option("--shader", r.options.shading, "gouraud | phong | flat")
      ->transform(enumTransformer(scene::kShadingWords))
      ->default_str("phong");
  cmd.add_option("--terms", terms_, "comma-separated subset of ambient,diffuse,specular")
      ->capture_default_str();
  cmd.add_option("--interp", r.options.interpolation, "perspective | affine")
      ->transform(enumTransformer(scene::kInterpolationWords))
      ->default_str("perspective");
  cmd.add_option("--visibility", r.options.visibility, "zbuffer | painter")
      ->transform(enumTransformer(scene::kVisibilityWords))
      ->default_str("zbuffer");
  cmd.add_option("--planes", r.options.planes,
                 "software attribute planes: llvmpipe (as GL) | precise (closer to the model)")
      ->transform(enumTransformer(scene::kPlanesWords))
      ->default_str("llvmpipe");
  cmd.add_option("--coordinates", r.options.coordinates,
                 "origin of the float frame: world | eye | lookat (docs/accuracy.md)")
      ->transform(enumTransformer(scene::kCoordinatesWords))
      ->default_str("lookat");
  cmd.add_option("--glsl-pow", r.options.glslPow,
                 "pow in the GLSL model: builtin | accurate (docs/accuracy.md)")
      ->transform(enumTransformer(scene::kGlslPowWords))
      ->default_str("builtin");
  cmd.add_option("--backend", r.backend, "GL driver: llvmpipe | softpipe")->capture_default_str();
  gl_.addTo(cmd);
  cmd.add_option("--threads", r.options.threads, "software threads (0: all cores)")
      ->check(CLI::Range(0, 1024));
  sizeOption_ = cmd.add_option("--size", size_, "override the image size, WxH");
  cmd.add_option("--view", view_,
                 "where a scene without a camera (a model file) is seen from: front | back | "
                 "left | right | top | bottom | iso | auto (iso, unless that sees a flat model "
                 "edge-on)")
      ->capture_default_str();
  cmd.add_option("--scene-out", r.sceneOut,
                 "write the scene built around a model file to this scene file (.json)");
  const auto all = cmd.get_options();
  return {all.begin() + static_cast<std::ptrdiff_t>(before), all.end()};
}

void RenderOptionGroup::apply(RenderArgs& r) const {
  r.options.terms = parseTerms(terms_);
  if (sizeOption_->count() > 0) r.size = parseSize(size_);  // "" is refused there
  r.gl = gl_.apply();
  const auto view = scene::viewNamed(view_);
  if (!view)
    throw core::InputError(
        "--view: expected front, back, left, right, top, bottom, iso or auto, got '" +
        shortText(view_) + "'");
  r.view = *view;
  if (!renderers::isGlBackend(r.backend))
    throw core::InputError("--backend: expected llvmpipe or softpipe, got '" +
                           shortText(r.backend) + "'");
}

CLI::Option* addRendererOption(CLI::App& cmd, scene::RendererKind& kind,
                               const std::string& description) {
  return cmd.add_option("--renderer", kind, description)
      ->transform(enumTransformer(scene::kRendererKindWords))
      ->default_str(scene::rendererKindName(kind));
}

}  // namespace phongdiff::app
