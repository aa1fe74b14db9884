#pragma once
// One frame of the software renderer in shading arithmetic T (float: the product;
// double: the oracle). Coverage and depth are float in both, so both see the same
// pixels and the same visible triangle; only the shading arithmetic differs. Private to
// the library: SoftwareRenderer renders frames with it, StageTimer runs its stages.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "Clipper.hpp"
#include "ShadeTriangle.hpp"
#include "TriangleSetup.hpp"
#include "phongdiff/core/Image.hpp"
#include "phongdiff/core/ThreadPool.hpp"
#include "phongdiff/scene/Limits.hpp"
#include "phongdiff/scene/PainterOrder.hpp"
#include "phongdiff/scene/PhongModel.hpp"
#include "phongdiff/scene/PixelExplanation.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"
#include "phongdiff/software/SimdKernel.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"

namespace phongdiff::software {

// Rows per band: the unit of rasterization work handed to a thread.
inline constexpr int kBandShift = 5;
inline constexpr int kBandRows = 1 << kBandShift;
// Vertices or triangles per unit of vertex-stage / setup work.
inline constexpr std::size_t kChunkSize = 1024;

class PipelineBase {
 public:
  virtual ~PipelineBase() = default;
  // One frame into `out`, reusing its storage when it has the frame's size: the vertex
  // stage, binning and the bands, in that order.
  virtual void render(core::ThreadPool& pool, core::Image& out) = 0;
  // The same stages one at a time (StageTimer), each from what the stages before it last
  // made. rasterizeBands is the bands' setup and rasterization without their shading.
  virtual void vertexStage(core::ThreadPool& pool) = 0;
  virtual void binning(core::ThreadPool& pool) = 0;
  virtual void bands(core::ThreadPool& pool, core::Image& out) = 0;
  virtual void rasterizeBands(core::ThreadPool& pool) = 0;
  // What the last render() did at image pixel (x, y), row 0 at the top (PipelineTrace.cpp,
  // docs/explain.md). Call only after render(), with a pixel inside the image.
  virtual scene::RendererExplanation explain(int x, int y) const = 0;
};

// The pipeline of `precision`, running `kernel` (usableSimdKernel's: Avx2 only where the
// CPU has it). Throws core::InputError for a scene it cannot render.
std::unique_ptr<PipelineBase> makePipeline(const scene::Scene& scene,
                                           const scene::RenderOptions& options, Precision precision,
                                           SimdKernel kernel);

// Calls f with the kernel as a compile-time constant (std::integral_constant): the one
// place where the choice becomes a template argument, once per stage call.
template <typename F>
decltype(auto) withKernel(SimdKernel kernel, F&& f) {
  if (kernel == SimdKernel::Avx2) return f(std::integral_constant<SimdKernel, SimdKernel::Avx2>{});
  return f(std::integral_constant<SimdKernel, SimdKernel::Scalar>{});
}

template <typename T>
class Pipeline final : public PipelineBase {
 public:
  Pipeline(const scene::Scene& scene, const scene::RenderOptions& options, SimdKernel kernel);
  void render(core::ThreadPool& pool, core::Image& out) override;
  void vertexStage(core::ThreadPool& pool) override;
  void binning(core::ThreadPool& pool) override;
  void bands(core::ThreadPool& pool, core::Image& out) override;
  void rasterizeBands(core::ThreadPool& pool) override;
  scene::RendererExplanation explain(int x, int y) const override;

 private:
  using V3 = scene::Vec3<T>;
  using V4 = glm::vec<4, T, glm::defaultp>;

  using ScreenVertex = software::ScreenVertex<T>;
  // ... and its varyings, by address.
  struct SetupVertex {
    ScreenVertex screen;
    std::array<const V3*, 3> attr;
  };
  // A vertex code besides the outcode's planes: no defined position, never drawn.
  static constexpr std::uint32_t kNotFinite = 1u << 31;

  struct ObjectData {
    std::vector<glm::vec3> positionsF;  // the oracle's positions cast to float: coverage
    std::vector<V3> positions, normals;
    std::vector<V3> colours;  // empty when the mesh has none: every vertex is white
    V3 white{T(1)};
    const V3& colour(std::size_t v) const { return colours.empty() ? white : colours[v]; }
    // Vertex v's varyings by slot (ShadeTriangle.hpp), the one gather of them for setup,
    // clipping and the planes: gouraud interpolates the lit colour alone (the other slots
    // null), phong (and flat, which reads none) the colour, position and normal.
    std::array<const V3*, 3> varyings(std::size_t v, bool gouraud) const {
      std::array<const V3*, 3> a{};
      if (gouraud) {
        a[kColour] = &lit[v];
      } else {
        a[kColour] = &colour(v);
        a[kPosition] = &positions[v];
        a[kNormal] = &normals[v];
      }
      return a;
    }
    // The scene's own index list: the scene outlives its frames (scene::Renderer).
    std::span<const glm::uvec3> triangles;
    std::int32_t firstPrimitive = 0;
    // Per frame:
    std::vector<V3> lit;  // gouraud vertex colours
    std::vector<ScreenVertex> screen;
    // Binning's rows: snapToFixed(window y) where the outcode is 0, else kOutsideFixedY
    // (which no vertex inside the frustum snaps to).
    std::vector<std::int32_t> fixedY;
    const glm::vec3& coveragePosition(std::size_t v) const {
      if constexpr (std::is_same_v<T, float>) return positions[v];
      return positionsF[v];
    }
  };
  // Vertex v's clip positions, for coverage in float and for the planes in T (the same
  // for float), computed again where the clipper needs them rather than kept per vertex.
  struct ClipPositions {
    glm::vec4 clip;
    V4 clipT;
  };
  ClipPositions clipPositions(const ObjectData& o, std::size_t v) const;
  // Vertex v's outcode, or kNotFinite where a clip coordinate is not finite: 0 where its
  // fixedY says so, else computed again (only vertices outside the frustum: not stored).
  std::uint32_t outcodeOf(const ObjectData& o, std::size_t v) const;

  // A triangle's winner id says where it came from: its place in the draw order, its
  // place in its clipped polygon's fan (0 when unclipped) and whether setup reversed its
  // first two vertices. Its setup and planes are made again from that wherever they are
  // needed, so that nothing per triangle is stored between the stages. The draw index
  // fits 27 bits (the constructor's triangle limit), a fan has at most 7 triangles.
  static constexpr int kIdDrawShift = 4;
  static_assert(kMaxClipVertices - 2 <= 8);
  static std::int32_t pieceId(std::uint32_t draw, std::uint32_t fan, bool swapped) {
    return static_cast<std::int32_t>(draw << kIdDrawShift | fan << 1 | (swapped ? 1u : 0u));
  }
  static std::uint32_t idDraw(std::int32_t id) {
    return static_cast<std::uint32_t>(id) >> kIdDrawShift;
  }
  static int idFan(std::int32_t id) { return id >> 1 & 7; }
  static std::array<int, 3> idOrder(std::int32_t id) {
    return (id & 1) != 0 ? std::array<int, 3>{1, 0, 2} : std::array<int, 3>{0, 1, 2};
  }

  // Binning: per triangle the bands [first, last] its pixel rows reach, as
  // first | last << 16, with kClippedSpan set for one that needs clipping; first > last
  // when it draws nothing. A band reads, in draw order, the spans of the blocks of kBlock
  // triangles whose range (blockBands_) reaches it: no sort, nothing per band written.
  static constexpr std::uint32_t kClippedSpan = 1u << 31;
  static constexpr std::uint32_t kNoSpan = 1;  // first 1 > last 0
  static_assert(scene::limits::kMaxImageSide / kBandRows < (1 << 15));
  static int spanFirst(std::uint32_t s) { return static_cast<int>(s & 0xFFFFu); }
  static int spanLast(std::uint32_t s) { return static_cast<int>(s >> 16 & 0x7FFFu); }

  // The three stages of a frame (Pipeline.cpp), with the kernel as a template argument.
  template <SimdKernel K>
  void vertexPass(core::ThreadPool& pool);
  template <SimdKernel K>
  void binningPass(core::ThreadPool& pool);
  // Each band rasterized, then shaded into *image unless it is null.
  template <SimdKernel K>
  void bandPass(core::ThreadPool& pool, core::Image* image);
  template <SimdKernel K>
  void vertexRange(ObjectData& o, const scene::PhongTerms<T>& terms, std::size_t begin,
                   std::size_t end);
  // bandOrder_: the bands with the most triangles first.
  void orderBands();
  // Calls f(vertices, clipped) for each triangle draw order entry `draw` becomes:
  // itself, or the fan of its clipped polygon; none when it cannot be seen.
  template <typename F>
  void forEachPiece(std::uint32_t draw, F&& f) const;
  // Sets up each piece of `draw` into dest() and calls f(its id) for those setup keeps.
  template <typename Dest, typename F>
  void forEachSetUp(std::uint32_t draw, Dest&& dest, F&& f) const;
  SetupVertex setupVertex(const ClipVertex<T>& v) const;
  // The rows [first, last] the pieces of clipped triangle `draw` cover; false for none.
  [[gnu::noinline]] bool clippedRowSpan(std::uint32_t draw, int& first, int& last) const;
  std::uint32_t bandSpan(std::uint32_t draw) const;  // the scalar reference of the lanes
  template <SimdKernel K>
  void binChunk(std::size_t c);  // PipelineBinning.cpp
  // Triangles per block: the unit in which a band picks its triangles from the spans.
  static constexpr std::size_t kBlock = 64;
  // The shading planes of the triangle with winner id `id`, as llvmpipe's setup makes them.
  void shadeTriangle(std::int32_t id, ShadeTriangle<T>& out) const;
  // shadeTriangle of each of a band's winners, into out[0 .. ids.size()).
  template <SimdKernel K>
  void shadeWinners(std::span<const std::int32_t> ids, ShadeTriangle<T>* out) const;
  // The same, for float and the AVX2 kernel: the unclipped ones' planes in lanes.
  void planesInLanes(std::span<const std::int32_t> ids, ShadeTriangle<T>* out) const;
  void planes(const std::array<SetupVertex, 3>& v, const std::array<int, 3>& order,
              const scene::TriangleRef& ref, ShadeTriangle<T>& out) const;
  V3 flatColour(const scene::TriangleRef& ref) const;
  // Draw order entry `draw`: painter's order, or the objects' triangles one after another.
  scene::TriangleRef refOf(std::uint32_t draw) const;
  std::int32_t primitiveOf(const scene::TriangleRef& ref) const {
    return objects_[ref.object].firstPrimitive + static_cast<std::int32_t>(ref.triangle);
  }
  // One band's visibility, made by rasterizeBand in buffers its caller owns (each render
  // thread's own, reused band after band, or explain's): per pixel the index of its winner
  // among the band's set-up triangles, whose winner ids are `ids`, and its depth.
  struct BandBuffers {
    std::vector<float> depth;
    std::vector<std::int32_t> winner;
    std::vector<std::int32_t> ids;
  };
  // One band's setup and rasterization (PipelineBand.cpp), then its shading
  // (PipelineShade.cpp).
  template <SimdKernel K>
  class BandRasterizer;
  template <SimdKernel K>
  void rasterizeBand(int band, BandBuffers& out) const;
  template <SimdKernel K>
  void shadeBand(int band, BandBuffers& in, core::Image& image) const;
  // explain's pieces (PipelineTrace.cpp).
  void explainVisible(std::int32_t winner, int px, int py, scene::RendererExplanation& e) const;
  glm::dvec3 barycentrics(std::int32_t winner, int px, int py) const;

  scene::RenderOptions options_;
  SimdKernel kernel_;
  int width_, height_;
  glm::vec3 background_;
  glm::mat4 mvpF_;
  glm::mat<4, 4, T, glm::defaultp> mvpT_;
  V3 eye_;
  std::vector<ObjectData> objects_;
  std::vector<V3> whiteRange_;  // kChunkSize white colours: the lighting of a colourless range
  std::vector<scene::PhongTerms<T>> terms_;
  std::vector<scene::TriangleRef> drawOrder_;  // painter's order only
  std::vector<double> bandLoad_;               // per frame, kept: no allocation per frame
  std::vector<int> bandOrder_;
  std::size_t drawCount_ = 0;             // triangles in the draw order
  glm::dvec3 frameOrigin_{0.0};           // explain reports positions in world space
  std::vector<std::string> objectNames_;  // for explain

  struct VertexRange {
    std::size_t object, begin, end;
  };
  std::vector<VertexRange> vertexRanges_;
  int bands_ = 0;

  // Per frame, kept to reuse their storage.
  std::vector<std::uint32_t> spans_;            // per draw order entry
  std::vector<std::array<int, 2>> chunkBands_;  // per chunk: the bands its spans reach
  std::vector<std::array<int, 2>> blockBands_;  // the same per block of kBlock triangles
};

}  // namespace phongdiff::software
