#pragma once
// An OSMesa core-profile 3.3 context, made current on a 1x1 dummy buffer that
// OSMesaMakeCurrent requires (we draw only into our own FBOs).
#include <vector>

#include "GlContext.hpp"

struct osmesa_context;  // OSMesaContext, kept out of this header

namespace phongdiff::gl_reference {

class OsmesaContext final : public GlContext {
 public:
  // Throws GlError when libOSMesa is missing, the context cannot be made, GL_RENDERER
  // does not name the backend, or this process already created OSMesa's gallium screen
  // with the other backend (Mesa picks the driver once per process).
  explicit OsmesaContext(GlBackend backend);
  ~OsmesaContext() override;

 private:
  void bind() override;
  void release() override;
  Loader loader() const override;

  osmesa_context* context_ = nullptr;
  std::vector<unsigned char> dummy_ = std::vector<unsigned char>(4);
};

}  // namespace phongdiff::gl_reference
