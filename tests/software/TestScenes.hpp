#pragma once
// The software renderer tests' scenes (support/TestScenes.hpp) and their renders.
#include "phongdiff/core/Image.hpp"
#include "phongdiff/scene/RenderOptions.hpp"
#include "phongdiff/scene/Scene.hpp"
#include "phongdiff/software/SoftwareRenderer.hpp"
#include "support/TestScenes.hpp"

namespace phongdiff::test {

inline core::Image renderScene(const scene::Scene& s, scene::RenderOptions o = {},
                               software::Precision p = software::Precision::Float) {
  software::SoftwareRenderer r(p);
  r.prepare(s, o);
  return r.render();
}

}  // namespace phongdiff::test
