#pragma once
// Invariants of a triangle mesh used by several tests.
#include <cstddef>
#include <map>
#include <utility>

#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene::test {

// How many triangles use each undirected edge.
std::map<std::pair<unsigned, unsigned>, int> edgeUse(const Mesh& mesh);

// Closed and consistently oriented: every edge is used by exactly two triangles, once
// in each direction.
bool isClosedAndConsistent(const Mesh& mesh);

}  // namespace phongdiff::scene::test
