#pragma once
// What an accepted input promises, checked on every accepted input: a reader that
// returns must have returned something every renderer can use. A broken promise
// throws BrokenPromise naming the input and what is wrong.
#include <string>

#include "phongdiff/core/Image.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::fuzz {

// Indices in range, one colour per position or none, finite positions, colours in [0, 1];
// with `withNormals`, one normal per position, unit or zero (the loader computes them).
void checkMesh(const scene::Mesh& mesh, const std::string& where, bool withNormals);

// At least one object, every mesh as above with normals, a finite camera and frustum.
void checkScene(const scene::Scene& scene);

// width x height > 0, 4 floats per pixel, triangle ids absent or one per pixel and
// >= -1; `unitRange`: each in [0, 1] (PNG). An EXR may hold NaN and Inf: compare
// classifies them as a difference of their own.
void checkImage(const core::Image& image, const std::string& where, bool unitRange);

}  // namespace phongdiff::fuzz
