#include "phongdiff/software/Pipeline.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

#include "BandSpansAvx2.hpp"
#include "BandWinnersAvx2.hpp"
#include "PipelinePieces.hpp"
#include "PlaneSetupAvx2.hpp"
#include "TileRasterizerAvx2.hpp"
#include "TriangleSetupAvx2.hpp"
#include "VertexLightingAvx2.hpp"
#include "VertexTransform.hpp"
#include "phongdiff/scene/InputError.hpp"
#include "phongdiff/scene/SceneFrame.hpp"
#include "phongdiff/scene/VertexNormals.hpp"
#include "phongdiff/software/BandShader.hpp"
#include "phongdiff/software/FillConvention.hpp"
#include "phongdiff/software/ShadingKernel.hpp"
#include "phongdiff/software/TileRasterizer.hpp"

namespace phongdiff::software {

template <typename T>
Pipeline<T>::Pipeline(const scene::Scene& world, const scene::RenderOptions& options)
    : options_(options),
      width_(world.image.width),
      height_(world.image.height),
      background_(world.image.background) {
  if (width_ <= 0 || height_ <= 0)
    throw scene::InputError(world.sourcePath, "/image", "a positive width and height");
  // The frame's camera and lights; each vertex is moved as it is converted, as
  // scene::moveOrigin moves it, so that the scene is not copied.
  frameOrigin_ = scene::frameOrigin(world, options.coordinates);
  const scene::Scene s = scene::movedShell(world, frameOrigin_);
  const glm::dmat4 mvp = s.camera.projection() * s.camera.view();
  mvpF_ = glm::mat4(mvp);
  if constexpr (std::is_same_v<T, float>)
    mvpT_ = mvpF_;
  else
    mvpT_ = mvp;
  eye_ = V3(s.camera.eye);

  std::int32_t first = 0;
  for (std::size_t oi = 0; oi < world.objects.size(); ++oi) {
    const scene::Mesh& mesh = world.objects[oi].mesh;
    const std::size_t nv = mesh.positions.size();
    for (const glm::uvec3& t : mesh.triangles)
      if (t.x >= nv || t.y >= nv || t.z >= nv)
        throw scene::InputError(s.sourcePath, "/objects/" + std::to_string(oi) + "/mesh",
                                "triangle indices within the vertex list");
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
    const bool hasColours = mesh.colors.size() == nv;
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
    o.firstPrimitive = first;
    first += static_cast<std::int32_t>(mesh.triangles.size());
    if (!hasColours && whiteRange_.empty()) whiteRange_.assign(kChunkSize, V3(T(1)));
    objects_.push_back(std::move(o));
    objectNames_.push_back(s.objects[oi].name);
    terms_.push_back(
        scene::makePhongTerms<T>(s.objects[oi].material, s, options.terms, options.model));
  }
  // The z-buffer draws the objects' triangles in their own order: refOf computes it.
  if (options.visibility == scene::Visibility::Painter)
    drawOrder_ = scene::painterOrder(world);  // the same order in either frame
  drawCount_ = static_cast<std::size_t>(first);
  bands_ = (height_ + kBandRows - 1) / kBandRows;
  for (std::size_t oi = 0; oi < objects_.size(); ++oi) {
    const std::size_t n = objects_[oi].positions.size();
    for (std::size_t b = 0; b < n; b += kChunkSize)
      vertexRanges_.push_back({oi, b, std::min(n, b + kChunkSize)});
  }
  // A winner id holds the draw index in its 27 high bits (pieceId).
  constexpr std::size_t kMaxTriangles = std::size_t{1} << (31 - kIdDrawShift);
  if (drawCount_ > kMaxTriangles)
    throw scene::InputError(world.sourcePath, "/objects",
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
  // Once per vertex what setup would otherwise compute for every triangle using it.
  if constexpr (std::is_same_v<T, float>) {
    const auto transform =
        shadingKernel() != ShadingKernel::Scalar ? transformVerticesAvx2 : transformVertices;
    transform(mvpF_, &o.positions[begin], end - begin, width_, height_, kNotFinite,
              &o.screen[begin], &o.code[begin], &o.fixedY[begin]);
  } else {
    for (std::size_t v = begin; v < end; ++v) {
      const ClipPositions p = clipPositions(o, v);
      o.screen[v] = screenVertexOf(p.clip, p.clipT, width_, height_);
      o.code[v] = finiteClip(p.clip) && finiteClip(p.clipT) ? outcode(p.clip) : kNotFinite;
      o.fixedY[v] = snapToFixed(o.screen[v].window.y);
    }
  }
  // Binning tells a triangle that needs clipping from its rows alone.
  for (std::size_t v = begin; v < end; ++v)
    o.fixedY[v] = o.code[v] == 0 ? o.fixedY[v] : kOutsideFixedY;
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
  const std::uint32_t c0 = o.code[idx.x], c1 = o.code[idx.y], c2 = o.code[idx.z];
  int first = 0, last = -1;
  std::uint32_t clipped = 0;
  if ((c0 | c1 | c2) == 0) {
    // Unclipped: the rows setupTriangle will find (it may still drop the triangle).
    const std::int32_t y0 = o.fixedY[idx.x], y1 = o.fixedY[idx.y], y2 = o.fixedY[idx.z];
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
      x[k] = p.x;
      y[k] = p.y;
      oow[k] = persp ? p.iw : T(1);
    }
    const PlaneSetup<T> setup(x, y, options_.planes == scene::Planes::Precise);
    s.originX = setup.origin()[0];
    s.originY = setup.origin()[1];
    s.oow = setup(oow[0], oow[1], oow[2]);
    const int first = options_.shading == scene::Shading::Gouraud ? kColour : 0;
    for (int a = first; a < 3; ++a)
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
void Pipeline<T>::shadeWinners(std::span<const std::int32_t> ids, ShadeTriangle<T>* out) const {
  const scene::Shading shading = options_.shading;
  if constexpr (std::is_same_v<T, float>) {
    if (shadingKernel() == ShadingKernel::Avx2 && shading != scene::Shading::Flat) {
      // Unclipped winners eight at a time in lanes (PlaneSetupAvx2.hpp, the same bits); their
      // setup vertices are their own, in the order setup chose. Clipped ones (rare) as below.
      const bool gouraud = shading == scene::Shading::Gouraud;
      const int firstVarying = gouraud ? kColour : 0;
      const bool perspective = options_.interpolation == scene::Interpolation::Perspective;
      const bool relative = options_.planes == scene::Planes::Precise;
      const ScreenVertex* screen[3][8];
      const V3* attr[3][3][8] = {};
      PlaneInputs8 in;
      std::size_t start = 0;
      int g = 0;
      auto planesOfGroup = [&] {
        if (g == 0) return;
        packPlaneInputs8Avx2(screen, attr, g, firstVarying, perspective, in);
        planes8Avx2(in, g, firstVarying, relative, out + start);
        g = 0;
      };
      for (std::size_t k = 0; k < ids.size(); ++k) {
        const std::int32_t id = ids[k];
        const std::uint32_t draw = idDraw(id);
        if ((spans_[draw] & kClippedSpan) != 0) {
          planesOfGroup();
          shadeTriangle(id, out[k]);
          continue;
        }
        if (g == 0) start = k;
        const scene::TriangleRef ref = refOf(draw);
        const ObjectData& o = objects_[ref.object];
        const glm::uvec3 idx = o.triangles[ref.triangle];
        const std::array<int, 3> order = idOrder(id);
        for (int v = 0; v < 3; ++v) {
          const unsigned i = idx[order[v]];
          screen[v][g] = &o.screen[i];
          if (gouraud) {
            attr[kColour][v][g] = &o.lit[i];
          } else {
            attr[kPosition][v][g] = &o.positions[i];
            attr[kNormal][v][g] = &o.normals[i];
            attr[kColour][v][g] = &o.colour(i);
          }
        }
        out[k].flat = V3(T(0));
        out[k].object = static_cast<std::int32_t>(ref.object);
        out[k].primitive = primitiveOf(ref);
        if (++g == 8) planesOfGroup();
      }
      planesOfGroup();
      return;
    }
  }
  for (std::size_t k = 0; k < ids.size(); ++k) shadeTriangle(ids[k], out[k]);
}

template <typename T>
void Pipeline<T>::rasterizeBand(int band, BandBuffers& out) const {
  // Each triangle binned here is set up here, into a small batch that stays in this
  // core's cache: set-up triangles never travel between threads, and none is stored.
  // A pixel's winner is written as the index of its triangle among the band's.
  constexpr int kBatch = 64;
  std::array<RasterTriangle, kBatch> tris;
  std::array<std::int32_t, kBatch> local;
  int n = 0;
  std::vector<std::int32_t>& ids = out.ids;
  ids.clear();
  const int y0 = band * kBandRows, y1 = std::min(y0 + kBandRows, height_);
  const std::size_t pixels = static_cast<std::size_t>(y1 - y0) * width_;
  out.depth.resize(pixels);
  out.winner.resize(pixels);
  const BandTarget target{width_, y0, y1, out.depth.data(), out.winner.data()};
  TileRasterizer::clear(target);
  const bool depthTest = options_.visibility == scene::Visibility::ZBuffer;
  auto flush = [&] {
    TileRasterizer::rasterize({tris.data(), static_cast<std::size_t>(n)},
                              {local.data(), static_cast<std::size_t>(n)}, depthTest, target);
    n = 0;
  };
  auto accept = [&](std::int32_t id) {
    local[n] = static_cast<std::int32_t>(ids.size());
    ids.push_back(id);
  };
  // Unclipped triangles are set up eight at a time where the CPU has AVX2 (the same bits:
  // TriangleSetupAvx2.hpp); the others, and any pending group before them, keep draw order.
  const bool lanes = shadingKernel() == ShadingKernel::Avx2;
  WindowTriangles8 group;
  SmallTriangles8 small;
  // Each vertex window is followed by ScreenVertex's x: the 16 bytes packWindows8Avx2 reads.
  static_assert(sizeof(ScreenVertex) >= sizeof(WindowVertex) + sizeof(float));
  const WindowVertex* corners[3][8];
  std::array<std::uint32_t, 8> groupDraw;
  int g = 0;
  auto setUpGroup = [&] {
    if (g == 0) return;
    if (n + 8 > kBatch) flush();
    for (int k = 0; k < 3; ++k)
      for (int i = g; i < 8; ++i) corners[k][i] = corners[k][0];  // read, not set up
    packWindows8Avx2(corners, group);
    unsigned swapped = 0;
    const unsigned kept =
        setupTriangles8Avx2(group, g, width_, height_, &tris[n], &swapped, y0, y1, small);
    const int base = n;
    // Lanes in order: a run of small ones is drawn at once, after the triangles before it.
    std::int32_t local[8];
    unsigned run = 0;
    auto drawRun = [&] {
      if (run == 0) return;
      if (n > 0) flush();
      drawSmallTrianglesAvx2(small, run, local, depthTest, target);
      run = 0;
    };
    const unsigned all = (1u << g) - 1u;
    if (kept == all && small.lanes == all) {
      // Every lane small (most groups of a fine mesh): their ids in one go.
      const std::size_t first = ids.size();
      ids.resize(first + static_cast<std::size_t>(g));
      for (int i = 0; i < g; ++i) {
        local[i] = static_cast<std::int32_t>(first) + i;
        ids[first + static_cast<std::size_t>(i)] =
            pieceId(groupDraw[static_cast<std::size_t>(i)], 0, (swapped >> i & 1u) != 0);
      }
      run = all;
      drawRun();
      g = 0;
      return;
    }
    for (int i = 0; i < g; ++i) {
      if ((kept >> i & 1u) == 0) continue;
      const std::int32_t id =
          pieceId(groupDraw[static_cast<std::size_t>(i)], 0, (swapped >> i & 1u) != 0);
      if ((small.lanes >> i & 1u) != 0) {
        local[i] = static_cast<std::int32_t>(ids.size());
        ids.push_back(id);
        run |= 1u << i;
        continue;
      }
      drawRun();
      if (n != base + i) tris[n] = tris[base + i];  // over a rejected or small lane
      accept(id);
      ++n;
    }
    drawRun();
    g = 0;
    if (n == kBatch) flush();
  };
  for (std::size_t c = 0; c < chunkBands_.size(); ++c) {
    if (band < chunkBands_[c][0] || band > chunkBands_[c][1]) continue;
    const std::size_t e = std::min(drawCount_, (c + 1) * kChunkSize);
    for (std::size_t block = c * kChunkSize; block < e; block += kBlock) {
      const std::array<int, 2>& reach = blockBands_[block / kBlock];
      if (band < reach[0] || band > reach[1]) continue;
      const std::size_t count = std::min(kBlock, e - block);
      std::uint64_t in = 0, clipped = 0;
      if (lanes) {
        in = bandMaskAvx2(&spans_[block], count, band, &clipped);
      } else {
        for (std::size_t k = 0; k < count; ++k) {
          const std::uint32_t span = spans_[block + k];
          if (spanFirst(span) <= band && band <= spanLast(span)) in |= std::uint64_t{1} << k;
        }
      }
      // The block's object, where it has one (its index triples then in one array).
      const scene::TriangleRef first = refOf(static_cast<std::uint32_t>(block));
      const bool oneObject =
          lanes && drawOrder_.empty() &&
          refOf(static_cast<std::uint32_t>(block + count - 1)).object == first.object;
      const ObjectData& o = objects_[first.object];
      const glm::uvec3* triangles = o.triangles.data() + first.triangle;
      for (; in != 0; in &= in - 1) {
        const int k = std::countr_zero(in);
        const std::size_t i = block + static_cast<std::size_t>(k);
        const auto d = static_cast<std::uint32_t>(i);
        if (oneObject && (clipped >> k & 1u) == 0) {
          const glm::uvec3 idx = triangles[k];
          for (int v = 0; v < 3; ++v) corners[v][g] = &o.screen[idx[v]].window;
          groupDraw[static_cast<std::size_t>(g)] = d;
          if (++g == 8) setUpGroup();
          continue;
        }
        if (lanes) {
          if ((spans_[i] & kClippedSpan) == 0) {
            const scene::TriangleRef ref = refOf(d);
            const ObjectData& on = objects_[ref.object];
            const glm::uvec3 idx = on.triangles[ref.triangle];
            for (int v = 0; v < 3; ++v) corners[v][g] = &on.screen[idx[v]].window;
            groupDraw[static_cast<std::size_t>(g)] = d;
            if (++g == 8) setUpGroup();
            continue;
          }
          setUpGroup();
        }
        forEachSetUp(
            d, [&]() -> RasterTriangle& { return tris[n]; },
            [&](std::int32_t id) {
              accept(id);
              if (++n == kBatch) flush();
            });
      }
    }
  }
  setUpGroup();
  if (n > 0) flush();
}

template <typename T>
void Pipeline<T>::shadeBand(int band, BandBuffers& in, scene::Image& image) const {
  // The planes of the band's winners only (a triangle crossing bands is set up once per
  // band), in the order the band's pixels first show them; the pixels are renumbered to
  // that list in the same pass.
  struct Scratch {
    std::vector<ShadeTriangle<T>> tris;
    std::vector<std::int32_t> slot;  // [local + 1]: the winner's place, kUnseenWinner, -1: none
    std::vector<std::int32_t> winners;
    std::vector<const ShadeTriangle<T>*> chunks;
  };
  thread_local Scratch scratch;
  std::vector<std::int32_t>& ids = in.ids;
  const int y0 = band * kBandRows, y1 = std::min(y0 + kBandRows, height_);
  const std::size_t pixels = static_cast<std::size_t>(y1 - y0) * width_;
  std::int32_t* winner = in.winner.data();
  scratch.slot.assign(ids.size() + 1, kUnseenWinner);
  scratch.slot[0] = -1;
  scratch.winners.resize(ids.size());
  std::size_t listed = 0;
  if (shadingKernel() == ShadingKernel::Avx2) {
    listed =
        listWinnersAvx2(winner, pixels, scratch.slot.data(), ids.data(), scratch.winners.data(), 0);
  } else {
    for (std::size_t i = 0; i < pixels; ++i) {
      const auto k = static_cast<std::size_t>(winner[i] + 1);
      std::int32_t at = scratch.slot[k];
      if (at == kUnseenWinner) {
        at = scratch.slot[k] = static_cast<std::int32_t>(listed);
        scratch.winners[listed++] = ids[k - 1];
      }
      winner[i] = at;
    }
  }
  scratch.winners.resize(listed);
  ids.swap(scratch.winners);
  const std::size_t won = ids.size();
  if (scratch.tris.size() < won) scratch.tris.resize(won);
  shadeWinners(ids, scratch.tris.data());
  scratch.chunks.clear();
  for (std::size_t k = 0; k < won; k += std::size_t{1} << kChunkIdBits)
    scratch.chunks.push_back(scratch.tris.data() + k);
  const ShadeInputs<T> inputs{{scratch.chunks}, &terms_, eye_, background_};
  BandShader<T>::shade(inputs, options_.shading, options_.interpolation, y0, y1, winner, image);
}

template <typename T>
void Pipeline<T>::render(ThreadPool& pool, scene::Image& image) {
  // Vertex stage, binning, then per band setup, rasterization and shading, in parallel
  // over fixed ranges; a triangle's id is its place in the draw order, so the result does
  // not depend on the threads.
  for (ObjectData& o : objects_) {
    const std::size_t n = o.positions.size();
    if (options_.shading == scene::Shading::Gouraud) o.lit.resize(n);
    o.screen.resize(n);
    o.code.resize(n);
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
    image = scene::Image(width_, height_);
  if (image.primitive.size() != pixels) image.primitive.resize(pixels);
  // The bands with the most triangles first (longest first), so that the threads end
  // together: each chunk's triangles counted evenly over the bands its range reaches.
  std::vector<double> load(static_cast<std::size_t>(bands_), 0.0);
  for (std::size_t c = 0; c < chunkBands_.size(); ++c) {
    const auto [lo, hi] = chunkBands_[c];
    for (int b = lo; b <= hi; ++b) load[static_cast<std::size_t>(b)] += 1.0 / (hi - lo + 1);
  }
  std::vector<int> order(static_cast<std::size_t>(bands_));
  for (int b = 0; b < bands_; ++b) order[static_cast<std::size_t>(b)] = b;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return load[static_cast<std::size_t>(a)] > load[static_cast<std::size_t>(b)];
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
