#pragma once
// One OSMesa core-profile 3.3 context. We never draw into the OSMesa buffer
// (a 1x1 dummy that OSMesaMakeCurrent requires), only into our own FBO.
#include <string>
#include <vector>

#include "phongdiff/gl_reference/GlBackend.hpp"

struct osmesa_context;  // OSMesaContext, kept out of this header

namespace phongdiff::gl_reference {

class GlContext {
 public:
  // Throws GlError when the context cannot be made, when GL_RENDERER does not
  // name the backend, or when this process already created the gallium screen
  // with the other backend (Mesa picks the driver once per process).
  explicit GlContext(GlBackend backend);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  void makeCurrent();  // before any GL call; contexts are current per thread
  GlBackend backend() const { return backend_; }
  // softpipe draws nothing when a fragment shader reads gl_PrimitiveID without a
  // geometry shader (measured), so programs add a pass-through geometry stage there.
  bool needsPrimitiveIdStage() const { return backend_ == GlBackend::Softpipe; }
  const std::string& renderer() const { return renderer_; }
  const std::string& version() const { return version_; }
  int maxUniformBlockBytes() const { return maxUniformBlockBytes_; }  // GL_MAX_UNIFORM_BLOCK_SIZE

 private:
  GlBackend backend_;
  osmesa_context* context_ = nullptr;
  std::vector<unsigned char> dummy_ = std::vector<unsigned char>(4);
  std::string renderer_;
  std::string version_;
  int maxUniformBlockBytes_ = 0;
};

// Throws GlError naming `where` when glGetError reports an error.
void checkGl(const char* where);

}  // namespace phongdiff::gl_reference
