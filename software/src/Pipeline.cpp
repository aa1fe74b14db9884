#include "phongdiff/software/Pipeline.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "BandSpansAvx2.hpp"
#include "PipelinePieces.hpp"
#include "VertexLightingAvx2.hpp"
#include "VertexTransform.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/scene/PreparedFrame.hpp"
#include "phongdiff/scene/VertexNormals.hpp"
#include "phongdiff/software/FillConvention.hpp"
#include "phongdiff/software/ShadingKernel.hpp"

namespace phongdiff::software {

template <typename T>
Pipeline<T>::Pipeline(const scene::Scene& world, const scene::RenderOptions& options)
    : options_(options),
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
void Pipeline<T>::vertexStage(ObjectData& o, const scene::PhongTerms<T>& terms, std::size_t begin,
                              std::size_t end) {
  // Once per vertex what setup would otherwise compute for every triangle using it. The
  // outcodes stay in this range's scratch: fixedY keeps whether they are 0.
  std::array<std::uint32_t, kChunkSize> code;
  assert(end - begin <= kChunkSize);
  if constexpr (std::is_same_v<T, float>) {
    const auto transform =
        shadingKernel() != ShadingKernel::Scalar ? transformVerticesAvx2 : transformVertices;
    transform(mvpF_, &o.positions[begin], end - begin, width_, height_, kNotFinite,
              &o.screen[begin], code.data(), &o.fixedY[begin]);
  } else {
    for (std::size_t v = begin; v < end; ++v) {
      const ClipPositions p = clipPositions(o, v);
      o.screen[v] = screenVertexOf(p.clip, p.clipT, width_, height_);
      code[v - begin] = finiteClip(p.clip) && finiteClip(p.clipT) ? outcode(p.clip) : kNotFinite;
      o.fixedY[v] = snapToFixed(o.screen[v].window.y);
    }
  }
  // Binning tells a triangle that needs clipping from its rows alone.
  for (std::size_t v = begin; v < end; ++v)
    o.fixedY[v] = code[v - begin] == 0 ? o.fixedY[v] : kOutsideFixedY;
  if (options_.shading == scene::Shading::Gouraud) {
    if constexpr (std::is_same_v<T, float>) {
      if (shadingKernel() == ShadingKernel::Avx2)
        return lightVerticesAvx2(terms, &o.positions[begin], &o.normals[begin],
                                 o.colours.empty() ? whiteRange_.data() : &o.colours[begin], eye_,
                                 end - begin, &o.lit[begin]);
    }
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
  return {screenVertexOf(v.clip, v.clipT, width_, height_), {&v.attr[0], &v.attr[1], &v.attr[2]}};
}

template <typename T>
bool Pipeline<T>::clippedRowSpan(std::uint32_t draw, int& first, int& last) const {
  // The union of what setup makes of the pieces.
  first = height_;
  last = -1;
  RasterTriangle r;
  forEachSetUp(
      draw, [&]() -> RasterTriangle& { return r; },
      [&](std::int32_t) {
        first = std::min(first, r.minY);
        last = std::max(last, r.maxY);
      });
  return first <= last;
}

template <typename T>
std::uint32_t Pipeline<T>::bandSpan(std::uint32_t draw) const {
  const scene::TriangleRef ref = refOf(draw);
  const ObjectData& o = objects_[ref.object];
  const glm::uvec3 idx = o.triangles[ref.triangle];
  const std::int32_t y0 = o.fixedY[idx.x], y1 = o.fixedY[idx.y], y2 = o.fixedY[idx.z];
  int first = 0, last = -1;
  std::uint32_t clipped = 0;
  if (y0 != kOutsideFixedY && y1 != kOutsideFixedY && y2 != kOutsideFixedY) {
    // Unclipped (every outcode 0): the rows setupTriangle will find (it may still drop the
    // triangle).
    const PixelRows rows = pixelRows(std::min({y0, y1, y2}), std::max({y0, y1, y2}), height_);
    first = rows.first;
    last = rows.last;
  } else {
    // Clipped, or culled by forEachPiece (rare): setup of the pieces says.
    clippedRowSpan(draw, first, last);
    clipped = kClippedSpan;
  }
  if (first > last) return kNoSpan;  // not drawn, or below or above the framebuffer
  return static_cast<std::uint32_t>(first / kBandRows) |
         static_cast<std::uint32_t>(last / kBandRows) << 16 | clipped;
}

template <typename T>
void Pipeline<T>::binChunk(std::size_t c) {
  const std::size_t b = c * kChunkSize;
  const std::size_t e = std::min(drawCount_, b + kChunkSize);
  if (!drawOrder_.empty() || shadingKernel() == ShadingKernel::Scalar) {
    for (std::size_t i = b; i < e; ++i) spans_[i] = bandSpan(static_cast<std::uint32_t>(i));
  } else {
    // The objects' triangles in their own order: the lanes take each object's part of the
    // chunk, and leave the triangles that need clipping to bandSpan.
    std::array<std::uint32_t, kChunkSize> needScalar;
    for (const ObjectData& o : objects_) {
      const auto first = static_cast<std::size_t>(o.firstPrimitive);
      const std::size_t from = std::max(b, first), to = std::min(e, first + o.triangles.size());
      if (from >= to) continue;
      const BandSpanInput in{o.triangles.data() + (from - first), to - from, o.fixedY.data(),
                             height_, kBandShift};
      const std::size_t n = bandSpansAvx2(in, &spans_[from], needScalar.data());
      for (std::size_t k = 0; k < n; ++k)
        spans_[from + needScalar[k]] = bandSpan(static_cast<std::uint32_t>(from + needScalar[k]));
    }
  }
  // The bands each block of kBlock reaches, which a band checks before the block's spans,
  // and the chunk's.
  std::array<int, 2 * kChunkSize / kBlock> range;
  if (shadingKernel() == ShadingKernel::Avx2) {
    blockBandsAvx2(&spans_[b], e - b, range.data());
  } else {
    for (std::size_t block = b; block < e; block += kBlock) {
      int l = std::numeric_limits<std::int32_t>::max(), h = -1;
      for (std::size_t i = block; i < std::min(e, block + kBlock); ++i)
        if (spanFirst(spans_[i]) <= spanLast(spans_[i])) {
          l = std::min(l, spanFirst(spans_[i]));
          h = std::max(h, spanLast(spans_[i]));
        }
      range[2 * ((block - b) / kBlock)] = l;
      range[2 * ((block - b) / kBlock) + 1] = h;
    }
  }
  std::array<int, 2> chunk{std::numeric_limits<std::int32_t>::max(), -1};
  for (std::size_t block = b; block < e; block += kBlock) {
    const std::size_t k = 2 * ((block - b) / kBlock);
    blockBands_[block / kBlock] = {range[k], range[k + 1]};
    chunk = {std::min(chunk[0], range[k]), std::max(chunk[1], range[k + 1])};
  }
  chunkBands_[c] = chunk;
}

template <typename T>
typename Pipeline<T>::V3 Pipeline<T>::flatColour(const scene::TriangleRef& ref) const {
  // Flat shading: centroid, unit face normal cross(b - a, c - a), mean vertex colour.
  const ObjectData& o = objects_[ref.object];
  const glm::uvec3 idx = o.triangles[ref.triangle];
  const V3 &p0 = o.positions[idx.x], &p1 = o.positions[idx.y], &p2 = o.positions[idx.z];
  const V3 centroid = (p0 + p1 + p2) / T(3);
  const V3 normal = scene::safeNormalize(glm::cross(p1 - p0, p2 - p0));
  const V3 colour = (o.colour(idx.x) + o.colour(idx.y) + o.colour(idx.z)) / T(3);
  return scene::phongShade(terms_[ref.object], centroid, normal, colour, eye_);
}

template <typename T>
void Pipeline<T>::planes(const std::array<SetupVertex, 3>& v, const std::array<int, 3>& order,
                         const scene::TriangleRef& ref, ShadeTriangle<T>& s) const {
  // Written in place, field by field: a returned copy would be read back in wider loads
  // than were written.
  s.flat = options_.shading == scene::Shading::Flat ? flatColour(ref) : V3(T(0));
  s.originX = s.originY = T(0);
  if (options_.shading != scene::Shading::Flat) {
    // Planes over the window positions in T (for the oracle from its double clip
    // positions), in setup vertex order.
    std::array<T, 3> x, y, oow;
    const bool persp = options_.interpolation == scene::Interpolation::Perspective;
    for (int k = 0; k < 3; ++k) {
      const ScreenVertex& p = v[order[k]].screen;
      x[k] = p.x();
      y[k] = p.y();
      oow[k] = persp ? p.iw : T(1);
    }
    const PlaneSetup<T> setup(x, y, options_.planes == scene::Planes::Precise);
    s.originX = setup.origin()[0];
    s.originY = setup.origin()[1];
    s.oow = setup(oow[0], oow[1], oow[2]);
    const int varyings =
        options_.shading == scene::Shading::Gouraud ? kGouraudVaryings : kPhongVaryings;
    for (int a = 0; a < varyings; ++a)
      for (int c = 0; c < 3; ++c) {
        std::array<T, 3> val;
        for (int k = 0; k < 3; ++k) val[k] = (*v[order[k]].attr[a])[c] * oow[k];
        s.attr[a][c] = setup(val[0], val[1], val[2]);
      }
  }
  s.object = static_cast<std::int32_t>(ref.object);
  s.primitive = primitiveOf(ref);
}

template <typename T>
void Pipeline<T>::shadeTriangle(std::int32_t id, ShadeTriangle<T>& out) const {
  const std::uint32_t draw = idDraw(id);
  const int fan = idFan(id);
  const scene::TriangleRef ref = refOf(draw);
  int i = 0;
  forEachPiece(draw, [&](const std::array<SetupVertex, 3>& v, bool) {
    if (i++ == fan) planes(v, idOrder(id), ref, out);
  });
}

template <typename T>
void Pipeline<T>::render(core::ThreadPool& pool, core::Image& image) {
  // Vertex stage, binning, then per band setup, rasterization and shading, in parallel
  // over fixed ranges; a triangle's id is its place in the draw order, so the result does
  // not depend on the threads.
  for (ObjectData& o : objects_) {
    const std::size_t n = o.positions.size();
    if (options_.shading == scene::Shading::Gouraud) o.lit.resize(n);
    o.screen.resize(n);
    o.fixedY.resize(n);
  }
  pool.run(static_cast<int>(vertexRanges_.size()), [&](int i) {
    const VertexRange& r = vertexRanges_[static_cast<std::size_t>(i)];
    vertexStage(objects_[r.object], terms_[r.object], r.begin, r.end);
  });
  pool.run(static_cast<int>(chunkBands_.size()),
           [&](int c) { binChunk(static_cast<std::size_t>(c)); });

  // Every pixel is written by the shading pass: the storage is reused as it is.
  const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
  if (image.width != width_ || image.height != height_ || image.rgba.size() != 4 * pixels)
    image = core::Image(width_, height_);
  if (image.primitive.size() != pixels) image.primitive.resize(pixels);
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
  pool.run(bands_, [&](int task) {
    // A band's buffers stay in its thread's cache for the next band; explain makes its own.
    thread_local BandBuffers buffers;
    const int band = order[static_cast<std::size_t>(task)];
    rasterizeBand(band, buffers);
    shadeBand(band, buffers, image);
  });
}

template class Pipeline<float>;
template class Pipeline<double>;

}  // namespace phongdiff::software
