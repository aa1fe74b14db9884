#pragma once
// Mesh files (docs/scene.md). OBJ and OFF have our own readers so that every fault
// names its line and the indices keep the file's topology; PLY has ours too (assimp's
// corrupted the heap on fuzzed files); STL goes through assimp. Positions are as in the file,
// colours in [0, 1] (empty when the file has none), normals are left empty: the loader computes
// them after transforming. Every fault throws InputError naming the file.
#include <string>
#include <string_view>

#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

// Dispatch on the extension, case-insensitive: .obj, .off, .ply, .stl.
// Also rejects a mesh without triangles.
Mesh importMesh(const std::string& path);

// The readers on text already in memory; `sourceName` is used in messages.
// OBJ: v x y z [r g b]; f with i, i/t, i/t/n, i//n, negative (relative) indices,
// polygons fan-triangulated; '#' comments; other statements ignored.
Mesh parseObj(std::string_view text, const std::string& sourceName);
// OFF / COFF: optional per-vertex colours (integers 0..255 or floats 0..1, optional alpha
// ignored); faces "k i1 .. ik" fan-triangulated; '#' comments.
Mesh parseOff(std::string_view text, const std::string& sourceName);
// PLY, ascii or binary (either endianness), header checked by size first: x y z and
// optional red green blue of element 'vertex' (integers divided by their type's maximum,
// floats clamped to [0, 1]); list 'vertex_indices' or 'vertex_index' of element 'face'
// fan-triangulated, faces under 3 indices dropped; other elements and properties skipped.
// Without colours, vertices at identical positions are merged (mergeIdenticalPositions).
Mesh parsePly(std::string_view bytes, const std::string& sourceName);

// Merges vertices at exactly the same position (colours are ignored: call it on an
// uncoloured mesh), keeping the first of each and renumbering the triangles.
void mergeIdenticalPositions(Mesh& mesh);

// STL (PLY: parsePly, after the budget check; whatever else assimp reads) with
// aiProcess_Triangulate | aiProcess_JoinIdenticalVertices; vertices at identical positions are
// merged so that STL's per-face vertices become one shared vertex. Colours from the first colour
// set. The file's declared counts are checked against its size and the memory budget before assimp
// reads it, and what assimp read is validated before its post-processing.
Mesh importWithAssimp(const std::string& path);

// The whole file, any bytes, its size checked against the memory budget first. Throws
// InputError(path, "cannot read: " + strerror) when it cannot be opened or read, and
// "cannot read: not a regular file" for a directory, FIFO or device.
std::string readTextFile(const std::string& path);

}  // namespace phongdiff::scene
