#include "phongdiff/software/Pipeline.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>

#include "VertexLightingAvx2.hpp"
#include "phongdiff/scene/InputError.hpp"
#include "phongdiff/scene/SceneFrame.hpp"
#include "phongdiff/scene/VertexNormals.hpp"
#include "phongdiff/software/BandShader.hpp"
#include "phongdiff/software/FillConvention.hpp"
#include "phongdiff/software/ShadingKernel.hpp"
#include "phongdiff/software/TileRasterizer.hpp"

namespace phongdiff::software {

// A chunk's pieces (up to kMaxClipVertices - 2 per clipped triangle) fit its id range.
static_assert(kChunkSize * (kMaxClipVertices - 2) <= (std::size_t{1} << kChunkIdBits));

namespace {

// GLSL's mat4 * vec4(p, 1): col0 * x + col1 * y + col2 * z + col3, left to right.
template <typename M, typename V>
auto transform(const M& m, const V& p) {
  return ((m[0] * p.x + m[1] * p.y) + m[2] * p.z) + m[3];
}

template <typename V>
bool finite(const V& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

}  // namespace

template <typename T>
Pipeline<T>::Pipeline(const scene::Scene& world, const scene::RenderOptions& options)
    : options_(options),
      width_(world.image.width),
      height_(world.image.height),
      background_(world.image.background) {
  if (width_ <= 0 || height_ <= 0)
    throw scene::InputError(world.sourcePath, "/image", "a positive width and height");
  std::optional<scene::Scene> moved;
  if (options.coordinates != scene::Coordinates::World)
    moved = scene::inFrame(world, options.coordinates);
  const scene::Scene& s = moved ? *moved : world;
  frameOrigin_ = scene::frameOrigin(world, options.coordinates);
  const glm::dmat4 mvp = s.camera.projection() * s.camera.view();
  mvpF_ = glm::mat4(mvp);
  if constexpr (std::is_same_v<T, float>)
    mvpT_ = mvpF_;
  else
    mvpT_ = mvp;
  eye_ = V3(s.camera.eye);

  std::int32_t first = 0;
  for (std::size_t oi = 0; oi < s.objects.size(); ++oi) {
    scene::Mesh mesh = s.objects[oi].mesh;
    for (const glm::uvec3& t : mesh.triangles)
      if (t.x >= mesh.positions.size() || t.y >= mesh.positions.size() ||
          t.z >= mesh.positions.size())
        throw scene::InputError(s.sourcePath, "/objects/" + std::to_string(oi) + "/mesh",
                                "triangle indices within the vertex list");
    if (mesh.normals.size() != mesh.positions.size()) scene::computeVertexNormals(mesh);
    ObjectData o;
    const bool hasColours = mesh.colors.size() == mesh.positions.size();
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      if constexpr (!std::is_same_v<T, float>) o.positionsF.push_back(glm::vec3(mesh.positions[v]));
      o.positions.push_back(V3(mesh.positions[v]));
      o.normals.push_back(V3(mesh.normals[v]));
      o.colours.push_back(hasColours ? V3(mesh.colors[v]) : V3(T(1)));
    }
    o.triangles = mesh.triangles;
    o.firstPrimitive = first;
    first += static_cast<std::int32_t>(mesh.triangles.size());
    objects_.push_back(std::move(o));
    objectNames_.push_back(s.objects[oi].name);
    terms_.push_back(
        scene::makePhongTerms<T>(s.objects[oi].material, s, options.terms, options.model));
  }
  if (options.visibility == scene::Visibility::Painter) {
    drawOrder_ = scene::painterOrder(world);  // the same order in either frame
  } else {
    for (std::uint32_t oi = 0; oi < objects_.size(); ++oi)
      for (std::uint32_t t = 0; t < objects_[oi].triangles.size(); ++t)
        drawOrder_.push_back({oi, t});
  }
  bands_ = (height_ + kBandRows - 1) / kBandRows;
  depth_.resize(static_cast<std::size_t>(width_) * height_);
  winner_.resize(static_cast<std::size_t>(width_) * height_);
  for (std::size_t oi = 0; oi < objects_.size(); ++oi) {
    const std::size_t n = objects_[oi].positions.size();
    for (std::size_t b = 0; b < n; b += kChunkSize)
      vertexRanges_.push_back({oi, b, std::min(n, b + kChunkSize)});
  }
  const std::size_t chunks = (drawOrder_.size() + kChunkSize - 1) / kChunkSize;
  if (chunks > (std::size_t{1} << (31 - kChunkIdBits)))
    throw scene::InputError(
        world.sourcePath, "/objects",
        "at most " + std::to_string(kChunkSize << (31 - kChunkIdBits)) + " triangles in all");
  chunks_.resize(chunks);
  chunkShade_.resize(chunks);
}

template <typename T>
void Pipeline<T>::vertexStage(ObjectData& o, const scene::PhongTerms<T>& terms, std::size_t begin,
                              std::size_t end) {
  for (std::size_t v = begin; v < end; ++v) {
    o.clip[v] = transform(mvpF_, o.coveragePosition(v));
    if constexpr (!std::is_same_v<T, float>) o.clipT[v] = transform(mvpT_, o.positions[v]);
    // Once per vertex what setup would otherwise compute for every triangle using it.
    const V4& clipT = o.clipPositionT(v);
    o.screen[v] = screenVertex(o.clip[v], clipT);
    o.code[v] = finite(o.clip[v]) && finite(clipT) ? outcode(o.clip[v]) : kNotFinite;
  }
  if (options_.shading == scene::Shading::Gouraud) {
    if constexpr (std::is_same_v<T, float>) {
      if (shadingKernel() == ShadingKernel::Avx2)
        return lightVerticesAvx2(terms, &o.positions[begin], &o.normals[begin], &o.colours[begin],
                                 eye_, end - begin, &o.lit[begin]);
    }
    for (std::size_t v = begin; v < end; ++v)
      o.lit[v] = scene::phongShade(terms, o.positions[v], o.normals[v], o.colours[v], eye_);
  }
}

template <typename T>
typename Pipeline<T>::ScreenVertex Pipeline<T>::screenVertex(const glm::vec4& clip,
                                                             const V4& clipT) const {
  // The window position in float, as llvmpipe's draw module; the planes' position and 1/w
  // in T from the clip position in T (the oracle's double), with the same operations.
  const float hw = 0.5f * static_cast<float>(width_), hh = 0.5f * static_cast<float>(height_);
  const float sy = kFramebufferYZeroTop ? -hh : hh;
  const T iw = T(1) / clipT.w;
  return {windowVertex(clip, width_, height_), clipT.x * iw * T(hw) + T(hw),
          clipT.y * iw * T(sy) + T(hh), iw};
}

template <typename T>
typename Pipeline<T>::SetupVertex Pipeline<T>::setupVertex(const ClipVertex<T>& v) const {
  return {screenVertex(v.clip, v.clipT), {&v.attr[0], &v.attr[1], &v.attr[2]}};
}

template <typename T>
void Pipeline<T>::assemble(std::uint32_t object, std::uint32_t triangle, Chunk& out) {
  const ObjectData& o = objects_[object];
  const glm::uvec3 idx = o.triangles[triangle];
  const std::uint32_t c0 = o.code[idx.x], c1 = o.code[idx.y], c2 = o.code[idx.z];
  if ((c0 | c1 | c2) & kNotFinite) return;  // no defined position: draw nothing
  // Entirely outside one frustum plane: nothing of it can be seen (draw's clip_tri).
  if (c0 & c1 & c2) return;

  V3 flat(T(0));
  if (options_.shading == scene::Shading::Flat) {
    // Flat shading: centroid, unit face normal cross(b - a, c - a), mean vertex colour.
    const V3 &p0 = o.positions[idx.x], &p1 = o.positions[idx.y], &p2 = o.positions[idx.z];
    const V3 centroid = (p0 + p1 + p2) / T(3);
    const V3 normal = scene::safeNormalize(glm::cross(p1 - p0, p2 - p0));
    const V3 colour = (o.colours[idx.x] + o.colours[idx.y] + o.colours[idx.z]) / T(3);
    flat = scene::phongShade(terms_[object], centroid, normal, colour, eye_);
  }
  const std::int32_t primitive = o.firstPrimitive + static_cast<std::int32_t>(triangle);
  const bool gouraud = options_.shading == scene::Shading::Gouraud;
  if ((c0 | c1 | c2) == 0) {
    std::array<SetupVertex, 3> v;
    for (int k = 0; k < 3; ++k) {
      const unsigned i = idx[k];
      v[k].screen = o.screen[i];
      v[k].attr = gouraud ? std::array<const V3*, 3>{nullptr, nullptr, &o.lit[i]}
                          : std::array<const V3*, 3>{&o.positions[i], &o.normals[i], &o.colours[i]};
    }
    emit(v, static_cast<std::int32_t>(object), primitive, flat, out);
    return;
  }
  std::array<ClipVertex<T>, kMaxClipVertices> poly;
  for (int k = 0; k < 3; ++k) {
    const unsigned v = idx[k];
    ClipVertex<T>& cv = poly[k];
    cv.clip = o.clip[v];
    cv.clipT = o.clipPositionT(v);
    if (gouraud) {
      cv.attr[kColour] = o.lit[v];
    } else {
      cv.attr[kPosition] = o.positions[v];
      cv.attr[kNormal] = o.normals[v];
      cv.attr[kColour] = o.colours[v];
    }
  }
  const bool screenLinear = options_.interpolation == scene::Interpolation::Affine;
  const int n = clipPolygon(poly, 3, c0 | c1 | c2, screenLinear);
  // draw's emit_poly with the last vertex provoking: (p[i-1], p[i], p[0]).
  for (int i = 2; i < n; ++i)
    emit({setupVertex(poly[i - 1]), setupVertex(poly[i]), setupVertex(poly[0])},
         static_cast<std::int32_t>(object), primitive, flat, out);
}

template <typename T>
void Pipeline<T>::emit(const std::array<SetupVertex, 3>& v, std::int32_t object,
                       std::int32_t primitive, const V3& flat, Chunk& out) {
  std::array<WindowVertex, 3> win;
  for (int k = 0; k < 3; ++k) win[k] = v[k].screen.window;
  RasterTriangle r;
  std::array<int, 3> order;
  if (!setupTriangle(win, width_, height_, r, order)) return;
  ShadeTriangle<T> s;
  s.flat = flat;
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
    const PlaneSetup<T> planes(x, y, options_.planes == scene::Planes::Precise);
    s.originX = planes.origin()[0];
    s.originY = planes.origin()[1];
    s.oow = planes(oow[0], oow[1], oow[2]);
    const int first = options_.shading == scene::Shading::Gouraud ? kColour : 0;
    for (int a = first; a < 3; ++a)
      for (int c = 0; c < 3; ++c) {
        std::array<T, 3> val;
        for (int k = 0; k < 3; ++k) val[k] = (*v[order[k]].attr[a])[c] * oow[k];
        s.attr[a][c] = planes(val[0], val[1], val[2]);
      }
  }
  s.object = object;
  s.primitive = primitive;
  out.raster.push_back(r);
  out.shade.push_back(s);
}

template <typename T>
void Pipeline<T>::bin(Chunk& chunk) const {
  // A counting sort by band: the lists keep draw order, and their storage is reused.
  chunk.bandStart.assign(static_cast<std::size_t>(bands_) + 1, 0);
  for (const RasterTriangle& r : chunk.raster)
    for (int band = r.minY / kBandRows; band <= r.maxY / kBandRows; ++band)
      ++chunk.bandStart[static_cast<std::size_t>(band) + 1];
  for (std::size_t b = 1; b < chunk.bandStart.size(); ++b)
    chunk.bandStart[b] += chunk.bandStart[b - 1];
  chunk.binned.resize(chunk.bandStart.back());
  for (std::uint32_t i = 0; i < chunk.raster.size(); ++i) {
    const RasterTriangle& r = chunk.raster[i];
    for (int band = r.minY / kBandRows; band <= r.maxY / kBandRows; ++band)
      chunk.binned[chunk.bandStart[static_cast<std::size_t>(band)]++] = i;
  }
  // Each start moved to the next band's: shift back.
  for (std::size_t b = chunk.bandStart.size() - 1; b > 0; --b)
    chunk.bandStart[b] = chunk.bandStart[b - 1];
  chunk.bandStart[0] = 0;
}

template <typename T>
void Pipeline<T>::setupChunk(std::size_t c) {
  Chunk& chunk = chunks_[c];
  chunk.raster.clear();
  chunk.shade.clear();
  const std::size_t b = c * kChunkSize;
  const std::size_t e = std::min(drawOrder_.size(), b + kChunkSize);
  for (std::size_t i = b; i < e; ++i) assemble(drawOrder_[i].object, drawOrder_[i].triangle, chunk);
  bin(chunk);
  chunkShade_[c] = chunk.shade.data();
}

template <typename T>
void Pipeline<T>::render(ThreadPool& pool, scene::Image& image) {
  // Vertex stage, then setup and binning, in parallel over fixed ranges; each chunk's
  // triangles keep their place and id, so the result does not depend on the threads.
  for (ObjectData& o : objects_) {
    const std::size_t n = o.positions.size();
    o.clip.resize(n);
    if constexpr (!std::is_same_v<T, float>) o.clipT.resize(n);
    if (options_.shading == scene::Shading::Gouraud) o.lit.resize(n);
    o.screen.resize(n);
    o.code.resize(n);
  }
  pool.run(static_cast<int>(vertexRanges_.size()), [&](int i) {
    const VertexRange& r = vertexRanges_[static_cast<std::size_t>(i)];
    vertexStage(objects_[r.object], terms_[r.object], r.begin, r.end);
  });
  pool.run(static_cast<int>(chunks_.size()),
           [&](int c) { setupChunk(static_cast<std::size_t>(c)); });

  // Every pixel is written by the shading pass: the storage is reused as it is.
  const std::size_t pixels = static_cast<std::size_t>(width_) * height_;
  if (image.width != width_ || image.height != height_ || image.rgba.size() != 4 * pixels)
    image = scene::Image(width_, height_);
  if (image.primitive.size() != pixels) image.primitive.resize(pixels);
  const ShadeInputs<T> inputs{{chunkShade_}, &terms_, eye_, background_};
  const bool depthTest = options_.visibility == scene::Visibility::ZBuffer;
  pool.run(bands_, [&](int band) {
    const int y0 = band * kBandRows, y1 = std::min(y0 + kBandRows, height_);
    const std::size_t offset = static_cast<std::size_t>(y0) * width_;
    const BandTarget target{width_, y0, y1, depth_.data() + offset, winner_.data() + offset};
    TileRasterizer::clear(target);
    for (std::size_t c = 0; c < chunks_.size(); ++c) {
      const Chunk& chunk = chunks_[c];
      const std::uint32_t* list = chunk.binned.data() + chunk.bandStart[band];
      const std::size_t count = chunk.bandStart[band + 1] - chunk.bandStart[band];
      if (count == 0) continue;
      TileRasterizer::rasterize(chunk.raster, {list, count},
                                static_cast<std::int32_t>(c << kChunkIdBits), depthTest, target);
    }
    BandShader<T>::shade(inputs, options_.shading, options_.interpolation, y0, y1, target.winner,
                         image);
  });
}

template class Pipeline<float>;
template class Pipeline<double>;

}  // namespace phongdiff::software
