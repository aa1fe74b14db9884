#include "Pipeline.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "BandSpansAvx2.hpp"
#include "VertexLightingAvx2.hpp"
#include "VertexTransform.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/PreparedFrame.hpp"
#include "phongdiff/scene/VertexNormals.hpp"

namespace phongdiff::software {

template <typename T>
Pipeline<T>::Pipeline(const scene::Scene& world, const scene::RenderOptions& options,
                      SimdKernel kernel)
    : options_(options),
      kernel_(usableSimdKernel(kernel)),
      width_(world.image.width),
      height_(world.image.height),
      background_(world.image.background) {
  if (width_ <= 0 || height_ <= 0)
    throw core::InputError(world.sourcePath, "/image", "a positive width and height");
  // The frame's camera, lights, terms, ids and order, and the meshes checked
  // (scene::prepareFrame); each vertex is moved as it is converted, p - origin in double.
  scene::PreparedFrame frame = scene::prepareFrame(world, options);
  frameOrigin_ = frame.origin;
  mvpF_ = glm::mat4(frame.mvp);
  if constexpr (std::is_same_v<T, float>)
    mvpT_ = mvpF_;
  else
    mvpT_ = frame.mvp;
  eye_ = V3(frame.shell.camera.eye);

  for (std::size_t oi = 0; oi < world.objects.size(); ++oi) {
    const scene::Mesh& mesh = world.objects[oi].mesh;
    const std::size_t nv = mesh.positions.size();
    auto moved = [&](std::size_t v) { return mesh.positions[v] - frameOrigin_; };
    std::vector<glm::dvec3> computedNormals;  // only for a mesh without normals
    if (mesh.normals.size() != nv) {
      scene::Mesh m;
      m.positions.resize(nv);
      for (std::size_t v = 0; v < nv; ++v) m.positions[v] = moved(v);
      m.triangles = mesh.triangles;
      scene::computeVertexNormals(m);
      computedNormals = std::move(m.normals);
    }
    const std::vector<glm::dvec3>& normals =
        computedNormals.empty() ? mesh.normals : computedNormals;
    ObjectData o;
    const bool hasColours = !mesh.colors.empty();  // then one per vertex (prepareFrame)
    if constexpr (!std::is_same_v<T, float>) o.positionsF.reserve(nv);
    o.positions.reserve(nv);
    o.normals.reserve(nv);
    if (hasColours) o.colours.reserve(nv);
    for (std::size_t v = 0; v < nv; ++v) {
      if constexpr (!std::is_same_v<T, float>) o.positionsF.push_back(glm::vec3(moved(v)));
      o.positions.push_back(V3(moved(v)));
      o.normals.push_back(V3(normals[v]));
      if (hasColours) o.colours.push_back(V3(mesh.colors[v]));
    }
    o.triangles = mesh.triangles;  // a view: see ObjectData
    o.firstPrimitive = frame.firstPrimitive[oi];
    if (!hasColours && whiteRange_.empty()) whiteRange_.assign(kChunkSize, V3(T(1)));
    objects_.push_back(std::move(o));
    objectNames_.push_back(world.objects[oi].name);
    terms_.push_back(frame.termsOf<T>(oi));
  }
  // The z-buffer draws the objects' triangles in their own order: refOf computes it.
  drawOrder_ = std::move(frame.painterOrder);
  drawCount_ = frame.triangleCount;
  bands_ = (height_ + kBandRows - 1) / kBandRows;
  for (std::size_t oi = 0; oi < objects_.size(); ++oi) {
    const std::size_t n = objects_[oi].positions.size();
    for (std::size_t b = 0; b < n; b += kChunkSize)
      vertexRanges_.push_back({oi, b, std::min(n, b + kChunkSize)});
  }
  // A winner id holds the draw index in its 27 high bits (pieceId).
  constexpr std::size_t kMaxTriangles = std::size_t{1} << (31 - kIdDrawShift);
  if (drawCount_ > kMaxTriangles)
    throw core::InputError(world.sourcePath, "/objects",
                           "at most " + std::to_string(kMaxTriangles) + " triangles in all");
  spans_.resize(drawCount_);
  chunkBands_.resize((drawCount_ + kChunkSize - 1) / kChunkSize);
  blockBands_.resize((drawCount_ + kBlock - 1) / kBlock);
}

template <typename T>
scene::TriangleRef Pipeline<T>::refOf(std::uint32_t draw) const {
  if (!drawOrder_.empty()) return drawOrder_[draw];
  std::uint32_t o = 0;
  while (o + 1 < objects_.size() &&
         objects_[o + 1].firstPrimitive <= static_cast<std::int32_t>(draw))
    ++o;
  return {o, draw - static_cast<std::uint32_t>(objects_[o].firstPrimitive)};
}

template <typename T>
template <SimdKernel K>
void Pipeline<T>::vertexRange(ObjectData& o, const scene::PhongTerms<T>& terms, std::size_t begin,
                              std::size_t end) {
  // Once per vertex what setup would otherwise compute for every triangle using it. The
  // outcodes stay in this range's scratch: fixedY keeps whether they are 0.
  std::array<std::uint32_t, kChunkSize> code;
  assert(end - begin <= kChunkSize);
  if constexpr (std::is_same_v<T, float>) {
    const auto transform = K == SimdKernel::Avx2 ? transformVerticesAvx2 : transformVertices;
    transform(mvpF_, &o.positions[begin], end - begin, width_, height_, kNotFinite,
              &o.screen[begin], code.data(), &o.fixedY[begin]);
  } else {
    for (std::size_t v = begin; v < end; ++v) {
      const ClipPositions p = clipPositions(o, v);
      o.screen[v] = screenVertexOf(p.clip, p.clipT, width_, height_, ViewportRounding::VertexStage);
      code[v - begin] = finiteClip(p.clip) && finiteClip(p.clipT) ? outcode(p.clip) : kNotFinite;
      o.fixedY[v] = snapToFixed(o.screen[v].window.y);
    }
  }
  // Binning tells a triangle that needs clipping from its rows alone.
  for (std::size_t v = begin; v < end; ++v)
    o.fixedY[v] = code[v - begin] == 0 ? o.fixedY[v] : kOutsideFixedY;
  if (options_.shading == scene::Shading::Gouraud) {
    if constexpr (std::is_same_v<T, float> && K == SimdKernel::Avx2)
      return lightVerticesAvx2(terms, &o.positions[begin], &o.normals[begin],
                               o.colours.empty() ? whiteRange_.data() : &o.colours[begin], eye_,
                               end - begin, &o.lit[begin]);
    for (std::size_t v = begin; v < end; ++v)
      o.lit[v] = scene::phongShade(terms, o.positions[v], o.normals[v], o.colour(v), eye_);
  }
}

template <typename T>
typename Pipeline<T>::ClipPositions Pipeline<T>::clipPositions(const ObjectData& o,
                                                               std::size_t v) const {
  const glm::vec4 clip = clipPosition(mvpF_, o.coveragePosition(v));
  if constexpr (std::is_same_v<T, float>)
    return {clip, clip};
  else
    return {clip, clipPosition(mvpT_, o.positions[v])};
}

template <typename T>
std::uint32_t Pipeline<T>::outcodeOf(const ObjectData& o, std::size_t v) const {
  if (o.fixedY[v] != kOutsideFixedY) return 0;
  const ClipPositions p = clipPositions(o, v);
  return finiteClip(p.clip) && finiteClip(p.clipT) ? outcode(p.clip) : kNotFinite;
}

template <typename T>
typename Pipeline<T>::SetupVertex Pipeline<T>::setupVertex(const ClipVertex<T>& v) const {
  return {screenVertexOf(v.clip, v.clipT, width_, height_, v.rounding),
          {&v.attr[0], &v.attr[1], &v.attr[2]}};
}

template <typename T>
void Pipeline<T>::render(core::ThreadPool& pool, core::Image& image) {
  // Vertex stage, binning, then per band setup, rasterization and shading, in parallel
  // over fixed ranges; a triangle's id is its place in the draw order, so the result does
  // not depend on the threads.
  withKernel(kernel_, [&](auto kernel) {
    constexpr SimdKernel kKernel = decltype(kernel)::value;
    vertexPass<kKernel>(pool);
    binningPass<kKernel>(pool);
    bandPass<kKernel>(pool, &image);
  });
}

template <typename T>
void Pipeline<T>::vertexStage(core::ThreadPool& pool) {
  withKernel(kernel_, [&](auto kernel) { vertexPass<decltype(kernel)::value>(pool); });
}

template <typename T>
void Pipeline<T>::binning(core::ThreadPool& pool) {
  withKernel(kernel_, [&](auto kernel) { binningPass<decltype(kernel)::value>(pool); });
}

template <typename T>
void Pipeline<T>::bands(core::ThreadPool& pool, core::Image& image) {
  withKernel(kernel_, [&](auto kernel) { bandPass<decltype(kernel)::value>(pool, &image); });
}

template <typename T>
void Pipeline<T>::rasterizeBands(core::ThreadPool& pool) {
  withKernel(kernel_, [&](auto kernel) { bandPass<decltype(kernel)::value>(pool, nullptr); });
}

template <typename T>
template <SimdKernel K>
void Pipeline<T>::vertexPass(core::ThreadPool& pool) {
  for (ObjectData& o : objects_) {
    const std::size_t n = o.positions.size();
    if (options_.shading == scene::Shading::Gouraud) o.lit.resize(n);
    o.screen.resize(n);
    o.fixedY.resize(n);
  }
  pool.run(static_cast<int>(vertexRanges_.size()), [&](int i) {
    const VertexRange& r = vertexRanges_[static_cast<std::size_t>(i)];
    vertexRange<K>(objects_[r.object], terms_[r.object], r.begin, r.end);
  });
}

template <typename T>
template <SimdKernel K>
void Pipeline<T>::binningPass(core::ThreadPool& pool) {
  pool.run(static_cast<int>(chunkBands_.size()),
           [&](int c) { binChunk<K>(static_cast<std::size_t>(c)); });
}

template <typename T>
template <SimdKernel K>
void Pipeline<T>::bandPass(core::ThreadPool& pool, core::Image* image) {
  if (image != nullptr) {
    // Every pixel is written by the shading pass: the storage is reused as it is.
    const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
    if (image->width != width_ || image->height != height_ || image->rgba.size() != 4 * pixels)
      *image = core::Image(width_, height_);
    if (image->primitive.size() != pixels) image->primitive.resize(pixels);
  }
  orderBands();
  pool.run(bands_, [&](int task) {
    // A band's buffers stay in its thread's cache for the next band; explain makes its own.
    thread_local BandBuffers buffers;
    const int band = bandOrder_[static_cast<std::size_t>(task)];
    rasterizeBand<K>(band, buffers);
    if (image != nullptr) shadeBand<K>(band, buffers, *image);
  });
}

template <typename T>
void Pipeline<T>::orderBands() {
  // The bands with the most triangles first (longest first), so that the threads end
  // together: each chunk's triangles counted evenly over the bands its range reaches.
  std::vector<double>& load = bandLoad_;
  load.assign(static_cast<std::size_t>(bands_), 0.0);
  for (std::size_t c = 0; c < chunkBands_.size(); ++c) {
    const auto [lo, hi] = chunkBands_[c];
    for (int b = lo; b <= hi; ++b) load[static_cast<std::size_t>(b)] += 1.0 / (hi - lo + 1);
  }
  std::vector<int>& order = bandOrder_;
  order.resize(static_cast<std::size_t>(bands_));
  for (int b = 0; b < bands_; ++b) order[static_cast<std::size_t>(b)] = b;
  // Ties in band order; std::sort works in place (std::stable_sort takes a buffer).
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    const double la = load[static_cast<std::size_t>(a)], lb = load[static_cast<std::size_t>(b)];
    return la > lb || (la == lb && a < b);
  });
}

std::unique_ptr<PipelineBase> makePipeline(const scene::Scene& scene,
                                           const scene::RenderOptions& options, Precision precision,
                                           SimdKernel kernel) {
  if (precision == Precision::Float)
    return std::make_unique<Pipeline<float>>(scene, options, kernel);
  return std::make_unique<Pipeline<double>>(scene, options, kernel);
}
template class Pipeline<float>;
template class Pipeline<double>;

}  // namespace phongdiff::software
