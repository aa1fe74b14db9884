#include "TimedRender.hpp"

#include <stdexcept>

#include "phongdiff/compare/NonFinite.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"

namespace phongdiff::app {

TimedRender renderTimed(scene::Renderer& r, const scene::Scene& s, const RenderArgs& args) {
  r.prepare(s, args.options);
  TimedRender out;
  out.times = timeFrames(args.repeat, [&] { r.renderInto(out.image); });
  out.description = r.description();
  out.provenance = r.provenance();
  return out;
}

TimedRender renderWith(scene::RendererKind kind, const scene::Scene& s, const RenderArgs& args) {
  auto renderer = renderers::makeRenderer(kind, args.backend, args.gl);
  return renderTimed(*renderer, s, args);
}

void refuseNonFinite(const core::Image& image, const std::string& renderer) {
  if (const long bad = compare::countNonFinitePixels(image); bad > 0)
    throw std::logic_error(renderer + " wrote " + std::to_string(bad) +
                           " non-finite pixels for a scene the loader accepted");
}

}  // namespace phongdiff::app
