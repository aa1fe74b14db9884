#include "Clipper.hpp"

#include <cmath>

namespace phongdiff::software {

namespace {

// dot(plane k, clip) as draw evaluates it; the zero terms of the dot product are exact,
// so this is the same float value.
template <typename V>
auto planeDistance(const V& c, int k) {
  switch (k) {
    case 0:
      return c.w - c.x;
    case 1:
      return c.x + c.w;
    case 2:
      return c.w - c.y;
    case 3:
      return c.y + c.w;
    case 4:
      return c.z + c.w;
    default:
      return c.w - c.z;
  }
}

template <typename S>
S lerp(S t, S from, S to) {
  return from + t * (to - from);  // draw's LINTERP(t, OUT, IN) = OUT + t * (IN - OUT)
}

// draw's interp(): dst = from + t (to - from), `from` being the vertex nearer the plane.
template <typename T>
ClipVertex<T> interpolate(const ClipVertex<T>& from, const ClipVertex<T>& to, int k,
                          bool screenLinear) {
  const float df = planeDistance(from.clip, k), dt = planeDistance(to.clip, k);
  const float t = df / (df - dt);
  ClipVertex<T> r;
  for (int i = 0; i < 4; ++i) r.clip[i] = lerp(t, from.clip[i], to.clip[i]);
  // The varyings' own t, in T: the oracle recomputes it from its double positions.
  const T dfT = planeDistance(from.clipT, k), dtT = planeDistance(to.clipT, k);
  const T tT = dfT / (dfT - dtT);
  for (int i = 0; i < 4; ++i) r.clipT[i] = lerp(tT, from.clipT[i], to.clipT[i]);
  T tv = tT;
  if (screenLinear) {
    // noperspective: t measured on the screen, along x, or y if x does not change.
    for (int a = 0; a < 2; ++a) {
      if (to.clipT[a] != from.clipT[a]) {
        const T toC = to.clipT[a] / to.clipT.w, fromC = from.clipT[a] / from.clipT.w;
        const T dstC = r.clipT[a] / r.clipT.w;
        const T ts = (dstC - fromC) / (toC - fromC);
        // An endpoint at or behind the eye (w <= 0) makes draw's t non-finite and
        // llvmpipe's pixels NaN; we keep the clip-space t there instead.
        if (std::isfinite(ts)) tv = ts;
        break;
      }
    }
  }
  for (std::size_t a = 0; a < r.attr.size(); ++a)
    for (int i = 0; i < 3; ++i) r.attr[a][i] = lerp(tv, from.attr[a][i], to.attr[a][i]);
  return r;
}

}  // namespace

std::uint32_t outcode(const glm::vec4& clip) {
  std::uint32_t code = 0;
  for (int k = 0; k < 6; ++k)
    if (!(planeDistance(clip, k) >= 0.0f)) code |= 1u << k;
  return code;
}

template <typename T>
int clipPolygon(std::array<ClipVertex<T>, kMaxClipVertices>& poly, int n, std::uint32_t planes,
                bool screenLinear) {
  std::array<ClipVertex<T>, kMaxClipVertices> out;
  for (int k = 0; k < 6 && n >= 3; ++k) {
    if (!(planes & (1u << k))) continue;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const ClipVertex<T>& prev = poly[i];
      const ClipVertex<T>& cur = poly[(i + 1) % n];
      const float dPrev = planeDistance(prev.clip, k), dCur = planeDistance(cur.clip, k);
      if (!std::isfinite(dPrev) || !std::isfinite(dCur)) return 0;  // draw discards NaN/Inf
      if (dPrev >= 0.0f) out[m++] = prev;
      const bool crosses = (dPrev >= 0.0f) != (dCur >= 0.0f);
      if (!crosses) continue;
      // From the vertex nearer the plane; on a tie from the inside one.
      const ClipVertex<T>& inside = dPrev >= 0.0f ? prev : cur;
      const ClipVertex<T>& outside = dPrev >= 0.0f ? cur : prev;
      const float dIn = dPrev >= 0.0f ? dPrev : dCur, dOut = dPrev >= 0.0f ? dCur : dPrev;
      out[m++] = -dOut < dIn ? interpolate(outside, inside, k, screenLinear)
                             : interpolate(inside, outside, k, screenLinear);
    }
    n = m;
    for (int i = 0; i < n; ++i) poly[i] = out[i];
  }
  return n < 3 ? 0 : n;
}

template int clipPolygon<float>(std::array<ClipVertex<float>, kMaxClipVertices>&, int,
                                std::uint32_t, bool);
template int clipPolygon<double>(std::array<ClipVertex<double>, kMaxClipVertices>&, int,
                                 std::uint32_t, bool);

}  // namespace phongdiff::software
