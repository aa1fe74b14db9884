#pragma once
// What a render is asked to do; shared by every renderer so that the command
// line maps onto all of them the same way (docs/cli.md).
namespace phongdiff::scene {

enum class Shading { Gouraud, Phong, Flat };
enum class Interpolation { Perspective, Affine };
enum class Visibility { ZBuffer, Painter };
// Interpolation planes of the float path (docs/accuracy.md, appendix B). Llvmpipe: the
// plane refers to pixel (0, 0) as lp_state_setup.c builds it (agrees with GL best).
// Precise: the same float gradients, referred to the triangle's first vertex.
enum class Planes { Llvmpipe, Precise };
// Origin of the frame the vertex stage and shading work in (docs/accuracy.md, appendix B):
// positions, lights and the eye minus that origin in double before the cast to float, the
// view matrix with the same rotation. World: 0; CameraRelative: the eye; LookAtRelative:
// the camera's lookat point. Every renderer honours it, so coverage still matches.
enum class Coordinates { World, CameraRelative, LookAtRelative };

// The seed's term selection: whole terms on or off.
// pow in the GLSL model (docs/accuracy.md §4). Builtin: GLSL pow, on llvmpipe
// exp2(n log2 x) whose error grows with n (1.1e-4 at n = 1000). Accurate: ln x from
// its atanh series near x = 1, below 3e-7 for every n. The C++ model uses std::pow.
enum class GlslPow { Builtin, Accurate };

struct Terms {
  bool ambient = true;
  bool diffuse = true;
  bool specular = true;
};

// The model's rules. The defaults are the model (docs/model.md); every other value is a
// common implementation mistake, reproduced on purpose by `phongdiff diagnose` to tell a
// user which one their render shows. Only the software renderer and the oracle follow
// them; the GL renderer draws the model and refuses anything else.
enum class Specular { Reflection, HalfVector };  // R.V (the model) or Blinn's N.H
struct ModelRules {
  bool specularGate = true;  // false: specular also where N.L <= 0
  Specular specular = Specular::Reflection;
  bool clamp = true;  // false: I is not clamped to [0, 1]
  bool operator==(const ModelRules&) const = default;
};

struct RenderOptions {
  Shading shading = Shading::Phong;
  Terms terms;
  Interpolation interpolation = Interpolation::Perspective;
  Visibility visibility = Visibility::ZBuffer;
  int threads = 0;  // 0: one per hardware thread
  Planes planes = Planes::Llvmpipe;
  Coordinates coordinates = Coordinates::LookAtRelative;
  GlslPow glslPow = GlslPow::Builtin;
  ModelRules model;  // the model unless diagnose asks for a mistake
};

}  // namespace phongdiff::scene
