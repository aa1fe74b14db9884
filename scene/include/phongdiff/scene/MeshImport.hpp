#pragma once
// Mesh files (docs/scene.md). OBJ and OFF have our own readers so that every fault
// names its line and the indices keep the file's topology; PLY and STL go
// through assimp. Positions are as in the file, colours in [0, 1] (empty when
// the file has none), normals are left empty: the loader computes them after
// transforming. Every fault throws InputError naming the file.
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

// PLY, STL (and whatever else assimp reads) with aiProcess_Triangulate |
// aiProcess_JoinIdenticalVertices; vertices at identical positions are merged so that
// STL's per-face vertices become one shared vertex. Colours from the first colour set.
// The file's declared counts are checked against its size and the memory budget before
// assimp reads it, and what assimp read is validated before its post-processing.
Mesh importWithAssimp(const std::string& path);

// The whole file, any bytes, its size checked against the memory budget first. Throws
// InputError(path, "cannot read: " + strerror) when it cannot be opened or read, and
// "cannot read: not a regular file" for a directory, FIFO or device.
std::string readTextFile(const std::string& path);

}  // namespace phongdiff::scene
