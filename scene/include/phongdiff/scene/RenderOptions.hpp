#pragma once
// What a render is asked to do; shared by every renderer so that the command
// line maps onto all of them the same way (SPEC §4, §7).
namespace phongdiff::scene {

enum class Shading { Gouraud, Phong, Flat };
enum class Interpolation { Perspective, Affine };
enum class Visibility { ZBuffer, Painter };

// The seed's term selection: whole terms on or off.
struct Terms {
  bool ambient = true;
  bool diffuse = true;
  bool specular = true;
};

struct RenderOptions {
  Shading shading = Shading::Phong;
  Terms terms;
  Interpolation interpolation = Interpolation::Perspective;
  Visibility visibility = Visibility::ZBuffer;
  int threads = 0;  // 0: one per hardware thread
};

}  // namespace phongdiff::scene
