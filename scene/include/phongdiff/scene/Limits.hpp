#pragma once
// The limits of what a scene may ask for, each with its reason. They are checked by
// the loader (and by --size), so every renderer sees the same accepted set of scenes;
// docs/reliability.md lists them.
namespace phongdiff::scene::limits {

// Image side in pixels: the GL reference's framebuffers (llvmpipe's maximum
// renderbuffer size) and a float image of 16384^2 = 4 GiB.
inline constexpr int kMaxImageSide = 16384;

// Lights per scene: the GL reference carries them in one uniform block (48 bytes each
// in std140, within llvmpipe's 64 KiB block limit); the software renderer takes the same.
inline constexpr int kMaxLights = 1024;

}  // namespace phongdiff::scene::limits
