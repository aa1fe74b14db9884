#pragma once
// Private to the loader: the "mesh" and "transform" values of a scene file.
#include <string>

#include "JsonNode.hpp"
#include "phongdiff/scene/ImportSummary.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "phongdiff/scene/Scene.hpp"
#include "phongdiff/scene/Transform.hpp"

namespace phongdiff::scene::detail {

// {"file": ...}, {"primitive": ...} or inline {"vertices", "triangles"[, "colors"]},
// each with an optional "color"; positions as given (no transform, no normals).
// A file's ImportSummary is added to `summary`.
Mesh readMeshSpec(const JsonNode& node, const std::string& baseDir, ImportSummary& summary);

// The same value as the parts it holds: a file's own (several for glTF, named after their
// nodes), else one part with an empty name. The file's summary is the MeshFile's.
MeshFile readMeshParts(const JsonNode& node, const std::string& baseDir);

Transform readTransform(const JsonNode& node);

}  // namespace phongdiff::scene::detail
