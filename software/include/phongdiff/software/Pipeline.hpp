#pragma once
// One frame of the software renderer in shading arithmetic T (float: the product;
// double: the oracle). Coverage and depth are float in both, so both see the same
// pixels and the same visible triangle; only the shading arithmetic differs.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "phongdiff/scene/Image.hpp"
#include "phongdiff/scene/PainterOrder.hpp"
#include "phongdiff/scene/PhongModel.hpp"
#include "phongdiff/scene/PixelExplanation.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"
#include "phongdiff/software/Clipper.hpp"
#include "phongdiff/software/ShadeTriangle.hpp"
#include "phongdiff/software/ThreadPool.hpp"
#include "phongdiff/software/TriangleSetup.hpp"

namespace phongdiff::software {

class PipelineBase {
 public:
  virtual ~PipelineBase() = default;
  virtual scene::Image render(ThreadPool& pool) = 0;
  // What the last render() did at image pixel (x, y), row 0 at the top (PipelineTrace.cpp,
  // docs/explain.md). Call only after render(), with a pixel inside the image.
  virtual scene::RendererExplanation explain(int x, int y) const = 0;
};

template <typename T>
class Pipeline final : public PipelineBase {
 public:
  Pipeline(const scene::Scene& scene, const scene::RenderOptions& options);
  scene::Image render(ThreadPool& pool) override;
  scene::RendererExplanation explain(int x, int y) const override;

 private:
  using V3 = scene::Vec3<T>;
  using V4 = glm::vec<4, T, glm::defaultp>;

  struct ObjectData {
    std::vector<glm::vec3> positionsF;  // cast to float once: coverage
    std::vector<V3> positions, normals, colours;
    std::vector<glm::uvec3> triangles;
    std::int32_t firstPrimitive = 0;
    // Per frame:
    std::vector<glm::vec4> clip;
    std::vector<V4> clipT;
    std::vector<V3> lit;  // gouraud vertex colours
  };

  struct Chunk {  // set-up triangles of one range of the draw order
    std::vector<RasterTriangle> raster;
    std::vector<ShadeTriangle<T>> shade;
  };

  void vertexStage(ObjectData& o, const scene::PhongTerms<T>& terms, std::size_t begin,
                   std::size_t end);
  void assemble(std::uint32_t object, std::uint32_t triangle, Chunk& out);
  void emit(const ClipVertex<T>& a, const ClipVertex<T>& b, const ClipVertex<T>& c,
            std::int32_t object, std::int32_t primitive, const V3& flat, Chunk& out);
  void bin();
  // explain's pieces (PipelineTrace.cpp).
  void explainVisible(std::int32_t winner, int px, int py, scene::RendererExplanation& e) const;
  glm::dvec3 barycentrics(std::int32_t winner, int px, int py) const;

  scene::RenderOptions options_;
  int width_, height_;
  glm::vec3 background_;
  glm::mat4 mvpF_;
  glm::mat<4, 4, T, glm::defaultp> mvpT_;
  V3 eye_;
  std::vector<ObjectData> objects_;
  std::vector<scene::PhongTerms<T>> terms_;
  std::vector<scene::TriangleRef> drawOrder_;
  glm::dvec3 frameOrigin_{0.0};           // explain reports positions in world space
  std::vector<std::string> objectNames_;  // for explain

  // Per frame, kept to reuse their storage.
  std::vector<Chunk> chunks_;
  std::vector<RasterTriangle> raster_;
  std::vector<ShadeTriangle<T>> shade_;
  std::vector<std::vector<std::uint32_t>> bins_;
  std::vector<float> depth_;
  std::vector<std::int32_t> winner_;
};

// Rows per band: the unit of rasterization work handed to a thread.
inline constexpr int kBandRows = 16;
// Vertices or triangles per unit of vertex-stage / setup work.
inline constexpr std::size_t kChunkSize = 1024;

}  // namespace phongdiff::software
