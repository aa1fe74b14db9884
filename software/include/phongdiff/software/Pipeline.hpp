#pragma once
// One frame of the software renderer in shading arithmetic T (float: the product;
// double: the oracle). Coverage and depth are float in both, so both see the same
// pixels and the same visible triangle; only the shading arithmetic differs.
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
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
  // One frame into `out`, reusing its storage when it has the frame's size.
  virtual void render(ThreadPool& pool, scene::Image& out) = 0;
  // What the last render() did at image pixel (x, y), row 0 at the top (PipelineTrace.cpp,
  // docs/explain.md). Call only after render(), with a pixel inside the image.
  virtual scene::RendererExplanation explain(int x, int y) const = 0;
};

template <typename T>
class Pipeline final : public PipelineBase {
 public:
  Pipeline(const scene::Scene& scene, const scene::RenderOptions& options);
  void render(ThreadPool& pool, scene::Image& out) override;
  scene::RendererExplanation explain(int x, int y) const override;

 private:
  using V3 = scene::Vec3<T>;
  using V4 = glm::vec<4, T, glm::defaultp>;

  // Where setup needs a vertex: its window position (coverage and depth) and, in T, its
  // position for the planes and 1/w.
  struct ScreenVertex {
    WindowVertex window;
    T x, y, iw;
  };
  // ... and its varyings, by address.
  struct SetupVertex {
    ScreenVertex screen;
    std::array<const V3*, 3> attr;
  };
  // A vertex code besides the outcode's planes: no defined position, never drawn.
  static constexpr std::uint32_t kNotFinite = 1u << 31;

  struct ObjectData {
    std::vector<glm::vec3> positionsF;  // the oracle's positions cast to float: coverage
    std::vector<V3> positions, normals, colours;
    std::vector<glm::uvec3> triangles;
    std::int32_t firstPrimitive = 0;
    // Per frame:
    std::vector<glm::vec4> clip;
    std::vector<V4> clipT;  // the oracle's clip positions in double (float: clip itself)
    std::vector<V3> lit;    // gouraud vertex colours
    std::vector<ScreenVertex> screen;
    std::vector<std::uint32_t> code;  // outcode, or kNotFinite
    const glm::vec3& coveragePosition(std::size_t v) const {
      if constexpr (std::is_same_v<T, float>) return positions[v];
      return positionsF[v];
    }
    const V4& clipPositionT(std::size_t v) const {
      if constexpr (std::is_same_v<T, float>) return clip[v];
      return clipT[v];
    }
  };

  // The set-up triangles of one range of the draw order, where setup wrote them (ids
  // (chunk << kChunkIdBits) + index: no concatenation), binned per band: band b's
  // triangles, in draw order, are binned[bandStart[b] .. bandStart[b + 1]).
  struct Chunk {
    std::vector<RasterTriangle> raster;
    std::vector<ShadeTriangle<T>> shade;
    std::vector<std::uint32_t> bandStart;
    std::vector<std::uint32_t> binned;
  };

  void vertexStage(ObjectData& o, const scene::PhongTerms<T>& terms, std::size_t begin,
                   std::size_t end);
  void assemble(std::uint32_t object, std::uint32_t triangle, Chunk& out);
  ScreenVertex screenVertex(const glm::vec4& clip, const V4& clipT) const;
  SetupVertex setupVertex(const ClipVertex<T>& v) const;
  void emit(const std::array<SetupVertex, 3>& v, std::int32_t object, std::int32_t primitive,
            const V3& flat, Chunk& out);
  void bin(Chunk& chunk) const;
  void setupChunk(std::size_t c);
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

  struct VertexRange {
    std::size_t object, begin, end;
  };
  std::vector<VertexRange> vertexRanges_;
  int bands_ = 0;

  // Per frame, kept to reuse their storage.
  std::vector<Chunk> chunks_;
  std::vector<const ShadeTriangle<T>*> chunkShade_;  // chunks_[c].shade.data()
  std::vector<float> depth_;
  std::vector<std::int32_t> winner_;
};

// Rows per band: the unit of rasterization work handed to a thread.
inline constexpr int kBandRows = 16;
// Vertices or triangles per unit of vertex-stage / setup work.
inline constexpr std::size_t kChunkSize = 1024;

}  // namespace phongdiff::software
