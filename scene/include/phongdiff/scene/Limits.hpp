#pragma once
// The limits of what a scene may ask for, each with its reason. They are checked by
// the loader (and by --size), so every renderer sees the same accepted set of scenes;
// docs/scene.md lists them. Together they keep every value the float renderers
// compute finite (the bound is worked out in docs/scene.md, "What float can carry").
namespace phongdiff::scene::limits {

// Image side in pixels: the GL reference's framebuffers (llvmpipe's maximum
// renderbuffer size) and a float image of 16384^2 = 4 GiB.
inline constexpr int kMaxImageSide = 16384;

// Lights per scene: the GL reference carries them in one uniform block (48 bytes each
// in std140, within llvmpipe's 64 KiB block limit); the software renderer takes the same.
inline constexpr int kMaxLights = 1024;

// Nesting of the scene's JSON: far above any real scene (which nests 5 deep), and it
// keeps every recursive walk of a document (dump, messages) shallow.
inline constexpr int kMaxJsonDepth = 64;

// ka, kd, ks: the result is clamped to 1 anyway, so larger values only risk overflow.
// With the attenuation cap below, one light adds at most 1e20 (kd + ks) <= 2e26 and
// kMaxLights lights at most 2e29, inside float's 3.4e38.
inline constexpr double kMaxCoefficient = 1e6;

// Phong exponent n: float resolves cos(angle) below 1 in steps of 6e-8, so at n = 1e6
// the highlight (1 - cos <~ 1/n) spans about 17 such steps; sharper is not renderable
// in float. 1e5 (data/hard/highlight_n1e5.json) stays well inside.
inline constexpr double kMaxPhongExponent = 1e6;
// ... and n is 0 or at least 1e-30: a smaller n is 0 in float (x^0 = 1) but not in
// double (0^n = 0), and a denormal one is flushed by GL but not by the CPU.
inline constexpr double kMinPhongExponent = 1e-30;

// Coordinates (vertices after the transform, eye, lookat, light positions, near, far):
// distances are then at most 3.5e18 and their squares 1.2e37, inside float range.
inline constexpr double kMaxCoordinate = 1e18;

// near, focal, each sensor size, |lookat - eye| and |up| at least this: a normal float
// with room to spare, so that the near plane never vanishes in float (a vertex at the
// eye would reach the rasterizer with w = 0) and the camera's quotients stay finite.
inline constexpr double kMinLength = 1e-18;

// far / near at most this: float depth (24 bits) no longer separates surfaces beyond
// about 1e7 (data/hard/depth_ratio.json); larger ratios lose the near plane in rounding.
inline constexpr double kMaxFarOverNear = 1e8;

// Attenuation coefficients kc, kl, kq: each 0 or in [1e-30, 1e30], so that each is a
// normal float (GL drivers flush denormals to zero, the software renderer does not).
inline constexpr double kMinAttenuation = 1e-30;
inline constexpr double kMaxAttenuation = 1e30;

// The half field of view's tangent (seed form: sensor / (2 focal), fovy form:
// tan(fovy / 2)) in [1e-6, 1e6]: the projection's scale 1 / tan stays a modest float,
// so clip coordinates stay far inside float range.
inline constexpr double kMinHalfFovTangent = 1e-6;
inline constexpr double kMaxHalfFovTangent = 1e6;

}  // namespace phongdiff::scene::limits
