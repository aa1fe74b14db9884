#include "GlContext.hpp"

#include "EglContext.hpp"
#include "phongdiff/gl_reference/GlError.hpp"
#ifdef PHONGDIFF_HAVE_OSMESA
#include "OsmesaContext.hpp"
#endif

namespace phongdiff::gl_reference {

std::unique_ptr<GlContext> makeGlContext(const GlTarget& target) {
  if (target.platform == GlPlatform::Egl)
    return std::make_unique<EglContext>(target.device, target.backend);
#ifdef PHONGDIFF_HAVE_OSMESA
  return std::make_unique<OsmesaContext>(target.backend);
#else
  throw GlError(
      "the GL platform osmesa was not built into this phongdiff (CMake PHONGDIFF_OSMESA "
      "is off, or OSMesa was not found); its GL reference runs on egl");
#endif
}

}  // namespace phongdiff::gl_reference
