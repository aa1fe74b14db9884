#include "TimedRender.hpp"

#include <stdexcept>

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

}  // namespace phongdiff::app
