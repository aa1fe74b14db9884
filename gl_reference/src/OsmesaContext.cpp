#include "OsmesaContext.hpp"

// glad first (GlContext.hpp): it stands in for <GL/gl.h>, which <GL/osmesa.h> would include.
#include "OsmesaLibrary.hpp"

#include <mutex>
#include <optional>

#include "GalliumScreen.hpp"
#include "phongdiff/gl_reference/GlError.hpp"

namespace phongdiff::gl_reference {

namespace {

// OSMesa creates its gallium screen once per process, reading GALLIUM_DRIVER then;
// later contexts reuse it whatever the variable says (measured, see docs).
std::optional<GlBackend> screenBackend;

}  // namespace

OsmesaContext::OsmesaContext(GlBackend backend) : GlContext(GlPlatform::Osmesa) {
  {
    const std::lock_guard<std::mutex> lock(galliumScreenMutex());
    if (screenBackend && *screenBackend != backend) {
      throw GlError("GL backend " + backendName(backend) + " requested, but this process already " +
                    "runs OSMesa on " + backendName(*screenBackend) +
                    " (Mesa picks the gallium driver once per process): use a separate process");
    }
    if (!screenBackend) setGalliumDriver(backend);

    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,  // we render into our own FBO with its own depth buffer
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           3,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           3,
                           0};
    context_ = osmesa().createContextAttribs(attribs, nullptr);
    if (!context_) throw GlError("OSMesaCreateContextAttribs failed (core profile 3.3, RGBA)");
    screenBackend = backend;  // the screen exists now, whatever happens below
  }
  GlContextInfo info;
  info.platform = GlPlatform::Osmesa;
  info.device = "software";
  info.backend = backend;
  try {
    finishSetup(info);
  } catch (...) {
    releaseIfCurrent();
    osmesa().destroyContext(context_);
    throw;
  }
}

OsmesaContext::~OsmesaContext() {
  releaseIfCurrent();
  osmesa().destroyContext(context_);
}

void OsmesaContext::bind() {
  if (!osmesa().makeCurrent(context_, dummy_.data(), GL_UNSIGNED_BYTE, 1, 1))
    throw GlError("OSMesaMakeCurrent failed");
}

void OsmesaContext::release() {
  osmesa().makeCurrent(nullptr, nullptr, 0, 0, 0);
}

GlContext::Loader OsmesaContext::loader() const {
  return {osmesa().getProcAddress, "OSMesaGetProcAddress"};
}

}  // namespace phongdiff::gl_reference
