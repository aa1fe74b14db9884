// Pipeline<T>'s shading of a band (rasterization.md section 8): its winners listed in the
// order its pixels first show them, their interpolation planes (eight at a time in lanes
// with the AVX2 kernel, as llvmpipe's setup makes them), then its pixels (BandShader).
#include <type_traits>

#include "BandShader.hpp"
#include "BandWinners.hpp"
#include "Pipeline.hpp"
#include "PipelinePieces.hpp"
#include "PlaneSetupAvx2.hpp"

namespace phongdiff::software {

template <typename T>
template <SimdKernel K>
void Pipeline<T>::shadeBand(int band, BandBuffers& in, core::Image& image) const {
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
  const auto list = K == SimdKernel::Avx2 ? listWinnersAvx2 : listWinners;
  const std::size_t listed =
      list(winner, pixels, scratch.slot.data(), ids.data(), scratch.winners.data(), 0);
  scratch.winners.resize(listed);
  ids.swap(scratch.winners);
  const std::size_t won = ids.size();
  if (scratch.tris.size() < won) scratch.tris.resize(won);
  shadeWinners<K>(ids, scratch.tris.data());
  scratch.chunks.clear();
  for (std::size_t k = 0; k < won; k += std::size_t{1} << kChunkIdBits)
    scratch.chunks.push_back(scratch.tris.data() + k);
  const ShadeInputs<T> inputs{{scratch.chunks}, &terms_, eye_, background_};
  BandShader<T>::template shade<K>(inputs, options_.shading, options_.interpolation, y0, y1, winner,
                                   image);
}

template <typename T>
template <SimdKernel K>
void Pipeline<T>::shadeWinners(std::span<const std::int32_t> ids, ShadeTriangle<T>* out) const {
  if constexpr (std::is_same_v<T, float> && K == SimdKernel::Avx2) {
    if (options_.shading != scene::Shading::Flat) return planesInLanes(ids, out);
  }
  for (std::size_t k = 0; k < ids.size(); ++k) shadeTriangle(ids[k], out[k]);
}

template <typename T>
void Pipeline<T>::planesInLanes(std::span<const std::int32_t> ids, ShadeTriangle<T>* out) const {
  // Unclipped winners eight at a time in lanes (PlaneSetupAvx2.hpp, the same bits); their
  // setup vertices are their own, in the order setup chose. Clipped ones (rare) one by one.
  const bool gouraud = options_.shading == scene::Shading::Gouraud;
  const int varyings = gouraud ? kGouraudVaryings : kPhongVaryings;
  const bool perspective = options_.interpolation == scene::Interpolation::Perspective;
  const bool relative = options_.planes == scene::Planes::Precise;
  const ScreenVertex* screen[3][8];
  const V3* attr[3][3][8] = {};
  PlaneInputs8 in;
  std::size_t start = 0;
  int g = 0;
  auto planesOfGroup = [&] {
    if (g == 0) return;
    packPlaneInputs8Avx2(screen, attr, g, varyings, perspective, in);
    planes8Avx2(in, g, varyings, relative, out + start);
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
      const std::array<const V3*, 3> a = o.varyings(i, gouraud);
      for (std::size_t slot = 0; slot < a.size(); ++slot) attr[slot][v][g] = a[slot];
    }
    out[k].flat = V3(T(0));
    out[k].object = static_cast<std::int32_t>(ref.object);
    out[k].primitive = primitiveOf(ref);
    if (++g == 8) planesOfGroup();
  }
  planesOfGroup();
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

// This file's members only: the class itself is instantiated in Pipeline.cpp.
template void Pipeline<float>::shadeTriangle(std::int32_t, ShadeTriangle<float>&) const;
template void Pipeline<double>::shadeTriangle(std::int32_t, ShadeTriangle<double>&) const;
template void Pipeline<float>::shadeBand<SimdKernel::Scalar>(int, BandBuffers&, core::Image&) const;
template void Pipeline<float>::shadeBand<SimdKernel::Avx2>(int, BandBuffers&, core::Image&) const;
template void Pipeline<double>::shadeBand<SimdKernel::Scalar>(int, BandBuffers&,
                                                              core::Image&) const;
template void Pipeline<double>::shadeBand<SimdKernel::Avx2>(int, BandBuffers&, core::Image&) const;

}  // namespace phongdiff::software
