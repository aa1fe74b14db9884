// Pipeline<T>::explain: what the last frame did at one pixel (docs/explain.md). It draws
// the pixel's band again with the frame's own code and inputs and shades with the same
// planePoint/varyingAt and phongShade as BandShader, so `value` is the image's pixel.
#include <algorithm>

#include "BandShader.hpp"
#include "FillConvention.hpp"
#include "Pipeline.hpp"
#include "PipelinePieces.hpp"
#include "VertexTransform.hpp"
#include "phongdiff/scene/TermRecorder.hpp"

namespace phongdiff::software {

namespace {

// The depth TileRasterizer computes at pixel (px, py), in its order of operations.
float depthAt(const RasterTriangle& t, int px, int py) {
  return std::clamp(planeDepth(t, px, py), 0.0f, 1.0f);
}

bool coversPixel(const RasterTriangle& t, int px, int py) {
  return px >= t.minX && px <= t.maxX && py >= t.minY && py <= t.maxY && covers(t, px, py);
}

template <typename T>
struct Interpolated {
  scene::Vec3<T> position, normal, colour;
};

template <bool Perspective, typename T>
Interpolated<T> interpolate(const ShadeTriangle<T>& s, int px, int py) {
  const PlanePoint<T> q = planePoint<Perspective>(s, px, py);
  return {varyingAt<Perspective>(s, q, kPosition), varyingAt<Perspective>(s, q, kNormal),
          varyingAt<Perspective>(s, q, kColour)};
}

template <typename T>
scene::Vec3<T> colourAt(const ShadeTriangle<T>& s, bool perspective, int px, int py) {
  if (perspective) return varyingAt<true>(s, planePoint<true>(s, px, py), kColour);
  return varyingAt<false>(s, planePoint<false>(s, px, py), kColour);
}

}  // namespace

template <typename T>
scene::RendererExplanation Pipeline<T>::explain(int x, int y) const {
  scene::RendererExplanation e;
  const int px = x, py = kFramebufferYZeroTop ? y : height_ - 1 - y;
  // The frame keeps no visibility buffers: the pixel's band is drawn again, by the same
  // code from the same inputs, hence to the same depth and winner.
  BandBuffers band;
  withKernel(kernel_,
             [&](auto kernel) { rasterizeBand<decltype(kernel)::value>(py / kBandRows, band); });
  const std::size_t at = static_cast<std::size_t>(py % kBandRows) * width_ + px;
  const std::int32_t local = band.winner[at];
  const std::int32_t winner = local < 0 ? -1 : band.ids[static_cast<std::size_t>(local)];
  // Every piece whose coverage holds the pixel centre, in draw order, set up again as the
  // band that drew it did.
  for (std::uint32_t draw = 0; draw < drawCount_; ++draw) {
    RasterTriangle r;
    forEachSetUp(
        draw, [&]() -> RasterTriangle& { return r; },
        [&](std::int32_t id) {
          if (!coversPixel(r, px, py)) return;
          if (id == winner) e.winner = static_cast<int>(e.history.size());
          e.history.push_back({primitiveOf(refOf(draw)), depthAt(r, px, py)});
        });
  }
  e.value = {background_.r, background_.g, background_.b, 0.0f};
  if (winner < 0) return e;
  e.covered = true;
  e.why = options_.visibility == scene::Visibility::ZBuffer
              ? "z-buffer: the smallest depth (LESS: a tie keeps the first drawn)"
              : "painter's order: the last drawn (no depth test)";
  e.depth = band.depth[at];
  explainVisible(winner, px, py, e);
  return e;
}

template <typename T>
void Pipeline<T>::explainVisible(std::int32_t winner, int px, int py,
                                 scene::RendererExplanation& e) const {
  ShadeTriangle<T> s{};
  shadeTriangle(winner, s);
  const ObjectData& o = objects_[static_cast<std::size_t>(s.object)];
  const glm::uvec3 idx = o.triangles[static_cast<std::size_t>(s.primitive - o.firstPrimitive)];
  const scene::PhongTerms<T>& terms = terms_[static_cast<std::size_t>(s.object)];
  e.triangle = s.primitive;
  e.object = s.object;
  e.objectName = objectNames_[static_cast<std::size_t>(s.object)];
  e.vertices = {idx.x, idx.y, idx.z};
  e.barycentrics = barycentrics(winner, px, py);
  const bool persp = options_.interpolation == scene::Interpolation::Perspective;
  // What the barycentrics make of the vertices, where the renderer interpolates nothing.
  const auto weighted = [&](const std::vector<V3>& attr) {
    glm::dvec3 sum(0.0);
    for (int k = 0; k < 3; ++k) sum += e.barycentrics[k] * glm::dvec3(attr[idx[k]]);
    return sum;
  };
  scene::Vec3<T> lit(T(0));
  switch (options_.shading) {
    case scene::Shading::Phong: {
      const Interpolated<T> v =
          persp ? interpolate<true>(s, px, py) : interpolate<false>(s, px, py);
      const scene::Vec3<T> n = scene::safeNormalize(v.normal);
      e.terms.emplace();
      lit = scene::phongShade(terms, v.position, n, v.colour, eye_, scene::TermRecorder{&*e.terms});
      e.position = glm::dvec3(v.position) + frameOrigin_;
      e.normalRaw = glm::dvec3(v.normal);
      e.normal = glm::dvec3(n);
      e.color = glm::dvec3(v.colour);
      break;
    }
    case scene::Shading::Gouraud: {
      lit = colourAt(s, persp, px, py);
      for (int k = 0; k < 3; ++k) {
        const unsigned v = idx[k];
        scene::ShadingTerms& t = e.vertexTerms.emplace_back();
        (void)scene::phongShade(terms, o.positions[v], o.normals[v], o.colour(v), eye_,
                                scene::TermRecorder{&t});
      }
      e.position = weighted(o.positions) + frameOrigin_;
      e.normalRaw = weighted(o.normals);
      e.normal = glm::dvec3(scene::safeNormalize(V3(e.normalRaw)));
      e.color = glm::dvec3(lit);
      e.notes.push_back(
          "gouraud: the model runs at the vertices (terms per vertex below); the pixel "
          "interpolates their clamped colours. Position and normal are the barycentric mix "
          "of the vertices', for orientation only: shading does not use them");
      break;
    }
    case scene::Shading::Flat: {
      const V3 &p0 = o.positions[idx.x], &p1 = o.positions[idx.y], &p2 = o.positions[idx.z];
      const V3 centroid = (p0 + p1 + p2) / T(3);
      const V3 raw = glm::cross(p1 - p0, p2 - p0);
      const V3 normal = scene::safeNormalize(raw);
      const V3 colour = (o.colour(idx.x) + o.colour(idx.y) + o.colour(idx.z)) / T(3);
      e.terms.emplace();
      lit =
          scene::phongShade(terms, centroid, normal, colour, eye_, scene::TermRecorder{&*e.terms});
      e.position = glm::dvec3(centroid) + frameOrigin_;
      e.normalRaw = glm::dvec3(raw);
      e.normal = glm::dvec3(normal);
      e.color = glm::dvec3(colour);
      e.notes.push_back(
          "flat: one colour per triangle, the model at the centroid with the face normal "
          "cross(b - a, c - a) and the mean vertex colour");
      break;
    }
  }
  // As BandShader writes it: the shading arithmetic's colour cast to float, alpha 1.
  e.value = {static_cast<float>(lit.r), static_cast<float>(lit.g), static_cast<float>(lit.b), 1.0f};
}

// The perspective-correct weights of the scene triangle's a, b, c at the pixel. They are
// carried through the clipper as a fourth varying would be (a crossing mixes its two
// endpoints' weights with the same t as the varyings), then set up and interpolated on
// the visible piece as planes() and the shading pass do a varying, in the renderer's
// arithmetic but with planes referred to the piece's first vertex.
template <typename T>
glm::dvec3 Pipeline<T>::barycentrics(std::int32_t winner, int px, int py) const {
  const scene::TriangleRef ref = refOf(idDraw(winner));
  const ObjectData& o = objects_[ref.object];
  const glm::uvec3 idx = o.triangles[ref.triangle];
  const int fan = idFan(winner);  // which triangle of the fan won
  const std::array<int, 3> order = idOrder(winner);

  std::array<ClipVertex<T>, kMaxClipVertices> poly;
  for (int k = 0; k < 3; ++k) {
    const ClipPositions p = clipPositions(o, idx[k]);
    poly[k].clip = p.clip;
    poly[k].clipT = p.clipT;
    poly[k].rounding = ViewportRounding::VertexStage;
    for (int j = 0; j < 3; ++j) poly[k].attr[j] = scene::Vec3<T>(T(0));
    poly[k].attr[0][k] = T(1);
  }
  const std::uint32_t codes = outcode(poly[0].clip) | outcode(poly[1].clip) | outcode(poly[2].clip);
  const bool persp = options_.interpolation == scene::Interpolation::Perspective;
  int n = 3;
  if (codes != 0) n = clipPolygon(poly, 3, codes, !persp);
  const int i = fan + 2;               // the winning fan triangle
  if (i >= n) return glm::dvec3(0.0);  // not reached: the winner is one of these pieces
  // forEachPiece's vertex order: unclipped (a, b, c), clipped fan (p[i-1], p[i], p[0]).
  const std::array<const ClipVertex<T>*, 3> v =
      codes == 0 ? std::array<const ClipVertex<T>*, 3>{&poly[0], &poly[1], &poly[2]}
                 : std::array<const ClipVertex<T>*, 3>{&poly[i - 1], &poly[i], &poly[0]};
  std::array<T, 3> x, y, oow;
  for (int k = 0; k < 3; ++k) {
    const ClipVertex<T>& c = *v[order[k]];
    const ScreenVertex p = screenVertexOf(c.clip, c.clipT, width_, height_, c.rounding);
    x[k] = p.x();
    y[k] = p.y();
    oow[k] = persp ? p.iw : T(1);
  }
  // Referred to the piece's first vertex (the precise planes): llvmpipe's, referred to
  // pixel (0, 0), would lose bits far from it and the weights would not sum to 1.
  const PlaneSetup<T> planes(x, y, true);
  ShadeTriangle<T> b{};
  b.originX = planes.origin()[0];
  b.originY = planes.origin()[1];
  b.oow = planes(oow[0], oow[1], oow[2]);
  for (int c = 0; c < 3; ++c) {
    std::array<T, 3> val;
    for (int k = 0; k < 3; ++k) val[k] = v[order[k]]->attr[0][c] * oow[k];
    b.attr[0][c] = planes(val[0], val[1], val[2]);
  }
  if (persp) return glm::dvec3(varyingAt<true>(b, planePoint<true>(b, px, py), 0));
  return glm::dvec3(varyingAt<false>(b, planePoint<false>(b, px, py), 0));
}

// This file's members only: the class itself is instantiated in Pipeline.cpp.
template scene::RendererExplanation Pipeline<float>::explain(int, int) const;
template scene::RendererExplanation Pipeline<double>::explain(int, int) const;

}  // namespace phongdiff::software
