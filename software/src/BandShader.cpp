#include "BandShader.hpp"

#include <type_traits>

#include "BandShaderAvx2.hpp"
#include "FillConvention.hpp"

namespace phongdiff::software {

namespace {

using scene::Shading;
using scene::Vec3;

// Image row of framebuffer row y: the framebuffer is y-up unless it is "Y = 0 at top".
inline int imageRow(int y, int height) {
  return kFramebufferYZeroTop ? y : height - 1 - y;
}

template <Shading S, bool Perspective, typename T>
Vec3<T> shadePixel(const ShadeInputs<T>& in, std::int32_t i, int px, int py) {
  const ShadeTriangle<T>& s = in.shade[i];
  if constexpr (S == Shading::Flat) {
    (void)px;
    (void)py;
    return s.flat;
  } else {
    const PlanePoint<T> q = planePoint<Perspective>(s, px, py);
    auto varying = [&](int a) { return varyingAt<Perspective>(s, q, a); };
    if constexpr (S == Shading::Gouraud) {
      return varying(kColour);
    } else {
      const Vec3<T> p = varying(kPosition);
      const Vec3<T> n = scene::safeNormalize(varying(kNormal));
      const Vec3<T> c = varying(kColour);
      return scene::phongShade((*in.terms)[s.object], p, n, c, in.eye);
    }
  }
}

template <Shading S, bool Perspective, typename T>
void shadeRows(const ShadeInputs<T>& in, int y0, int y1, const std::int32_t* winner,
               core::Image& image) {
  const int w = image.width;
  for (int py = y0; py < y1; ++py) {
    const int row = imageRow(py, image.height);
    float* out = image.pixel(0, row);
    std::int32_t* prim = image.primitive.data() + static_cast<std::size_t>(row) * w;
    const std::int32_t* win = winner + static_cast<std::size_t>(py - y0) * w;
    for (int px = 0; px < w; ++px, out += 4) {
      const std::int32_t i = win[px];
      if (i < 0) {
        out[0] = in.background.r;
        out[1] = in.background.g;
        out[2] = in.background.b;
        out[3] = 0.0f;
        prim[px] = -1;
        continue;
      }
      const Vec3<T> c = shadePixel<S, Perspective, T>(in, i, px, py);
      out[0] = static_cast<float>(c.r);
      out[1] = static_cast<float>(c.g);
      out[2] = static_cast<float>(c.b);
      out[3] = 1.0f;
      prim[px] = in.shade[i].primitive;
    }
  }
}

}  // namespace

template <typename T>
template <SimdKernel Kernel>
void BandShader<T>::shade(const ShadeInputs<T>& in, Shading shading,
                          scene::Interpolation interpolation, int y0, int y1,
                          const std::int32_t* winner, core::Image& image) {
  if constexpr (std::is_same_v<T, float> && Kernel == SimdKernel::Avx2) {
    if (shading == Shading::Phong)
      return shadePhongRowsAvx2(in, interpolation, y0, y1, winner, image);
    if (shading == Shading::Gouraud)
      return shadeGouraudRowsAvx2(in, interpolation, y0, y1, winner, image);
  }
  const bool persp = interpolation == scene::Interpolation::Perspective;
  switch (shading) {
    case Shading::Flat:
      return shadeRows<Shading::Flat, false, T>(in, y0, y1, winner, image);
    case Shading::Gouraud:
      return persp ? shadeRows<Shading::Gouraud, true, T>(in, y0, y1, winner, image)
                   : shadeRows<Shading::Gouraud, false, T>(in, y0, y1, winner, image);
    case Shading::Phong:
      return persp ? shadeRows<Shading::Phong, true, T>(in, y0, y1, winner, image)
                   : shadeRows<Shading::Phong, false, T>(in, y0, y1, winner, image);
  }
}

template void BandShader<float>::shade<SimdKernel::Scalar>(const ShadeInputs<float>&, Shading,
                                                           scene::Interpolation, int, int,
                                                           const std::int32_t*, core::Image&);
template void BandShader<float>::shade<SimdKernel::Avx2>(const ShadeInputs<float>&, Shading,
                                                         scene::Interpolation, int, int,
                                                         const std::int32_t*, core::Image&);
template void BandShader<double>::shade<SimdKernel::Scalar>(const ShadeInputs<double>&, Shading,
                                                            scene::Interpolation, int, int,
                                                            const std::int32_t*, core::Image&);
template void BandShader<double>::shade<SimdKernel::Avx2>(const ShadeInputs<double>&, Shading,
                                                          scene::Interpolation, int, int,
                                                          const std::int32_t*, core::Image&);

}  // namespace phongdiff::software
