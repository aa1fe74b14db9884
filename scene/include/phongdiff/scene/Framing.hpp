#pragma once
// The scene built around a model (docs/scene.md, "Model files and framing"): the camera
// that frames the bounding sphere from one of seven fixed directions, the default light
// rig and material. A scene file without "camera" or "lights" gets the same.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "phongdiff/scene/Bounds.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

// Where the eye sits, seen from the model: front is +Z (looking down -Z, +Y up), right +X,
// top +Y (with -Z up), iso (1, 1, 1) (+Y up); back, left and bottom the opposites. Auto
// is iso unless the model is seen nearly edge-on from there (autoView).
enum class View { Front, Back, Left, Right, Top, Bottom, Iso, Auto };

// What a scene file may leave out, and a model file always does.
struct SceneDefaults {
  View view = View::Auto;
  // The image the camera is framed for (--size); a model file's image; else 512 x 512.
  std::optional<std::pair<int, int>> size;
};

// The view named `name` (front, back, left, right, top, bottom, iso, auto), or nothing.
std::optional<View> viewNamed(std::string_view name);
const char* viewName(View view);

// Vertical field of view of a framed camera, and the fraction of the shorter image side
// (from its centre to its edge) that the bounding sphere's outline spans.
constexpr double kFramingFovyDeg = 40.0;
constexpr double kFramingFill = 0.85;

// The eye, look-at point and up vector of `view` framing `bounds` in an image of aspect
// `aspect` (width / height): the look-at point is the sphere's centre, the eye on the
// view's direction at the distance where the sphere's outline spans kFramingFill of the
// shorter side. Throws InputError(file, ...) when the sphere has no extent (all vertices
// in one point) or is not finite.
struct Framing {
  glm::dvec3 eye;
  glm::dvec3 lookat;
  glm::dvec3 up;
};
Framing frameSphere(const BoundingSphere& bounds, View view, double aspect,
                    const std::string& file);

// Below this share of their area (sum of |n . d| area over sum of area, for the unit
// view direction d and unit face normals n) the faces are seen nearly edge-on: a flat
// model at less than about 12 degrees from its plane. A sphere shows 0.5, a cube or a
// plane facing an axis 0.577 from iso.
constexpr double kEdgeOnShare = 0.2;

// The named view Auto means for `scene`'s triangles: Iso when it shows them at least
// kEdgeOnShare of their area, else the first of front, back, left, right, top, bottom
// that shows the most (a flat model is then seen from its face, not its edge).
View autoView(const Scene& scene);

// The share of the triangles' area that `view` (not Auto) shows, as in kEdgeOnShare;
// 0 for a scene without area.
double viewedAreaShare(const Scene& scene, View view);

// Three white-ish point lights fixed to the camera (key above left of the eye, fill at
// right, rim behind the model), at the eye's distance from the centre; and the ambient.
std::vector<Light> defaultLights(const BoundingSphere& bounds, const Framing& framing);
constexpr double kDefaultAmbient = 0.3;

// The material of a model file's object.
Material defaultMaterial();

}  // namespace phongdiff::scene
