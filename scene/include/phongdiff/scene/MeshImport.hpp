#pragma once
// Mesh files (docs/scene.md). OBJ, OFF, PLY and ASCII STL have our own readers, so that every
// fault names its line (or byte) and the indices keep the file's topology; binary STL and
// glTF 2.0 go through assimp. Text is read in any of the encodings of TextEncoding.hpp.
// Polygons are triangulated by PolygonTriangulator, which drops and counts degenerate faces;
// points and lines are counted and ignored (ImportSummary). Positions are as in the file,
// colours in [0, 1] (empty when the file has none), normals are left empty: the loader
// computes them after transforming. Every fault throws InputError naming the file.
#include <string>
#include <string_view>
#include <vector>

#include "phongdiff/scene/ImportSummary.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene {

// One named piece of a mesh file. Every format but glTF gives one part, named after the
// file; a glTF file gives one per mesh primitive that a node places (the node's transform
// applied), named after the node.
struct MeshPart {
  std::string name;
  Mesh mesh;
};

struct MeshFile {
  std::vector<MeshPart> parts;  // at least one, with at least one triangle among them
  ImportSummary summary;
};

// Whether `path` names a mesh file by its extension, any case: .obj .off .ply .stl .gltf .glb.
bool isMeshFile(const std::string& path);

// Dispatch on the extension (isMeshFile). Rejects a file without triangles.
MeshFile readMeshFile(const std::string& path);

// The parts in one mesh, in order.
Mesh joinParts(MeshFile file);

// joinParts(readMeshFile(path)): the summary is dropped.
Mesh importMesh(const std::string& path);

// The readers on text already in memory (UTF-8; decodeText first for other encodings);
// `sourceName` is used in messages, `summary` counts what was triangulated, dropped or
// ignored (the forms without it drop the counts).
// OBJ: v x y z, x y z w (w ignored) or x y z r g b; f with i, i/t, i/t/n, i//n (t and n
// may be empty: 1/, 1//, 2/2/), negative (relative) indices, faces of 1 or 2 corners
// counted as degenerate; p and l counted; '#' comments; a line ending in '\' continues
// on the next (faults name the first line); other statements ignored.
Mesh parseObj(std::string_view text, const std::string& sourceName);
Mesh parseObj(std::string_view text, const std::string& sourceName, ImportSummary& summary);
// OFF / COFF: the vertex count may be glued to the keyword ("OFF8 6 12"); optional
// per-vertex colours (integers 0..255 or floats 0..1, optional alpha ignored); faces
// "k i1 .. ik", any face colour after them ignored; '#' comments.
Mesh parseOff(std::string_view text, const std::string& sourceName);
Mesh parseOff(std::string_view text, const std::string& sourceName, ImportSummary& summary);
// PLY, ascii or binary (either endianness), header checked by size first: x y z and
// optional red green blue of element 'vertex' (integers divided by their type's maximum,
// floats clamped to [0, 1]); list 'vertex_indices' or 'vertex_index' of element 'face'
// (faces of 1 and 2 indices are points and lines); the same list of element 'tristrips'
// as triangle strips (-1 restarts; odd triangles turned to keep the strip's orientation;
// degenerate ones counted); 'edge' elements are lines; other elements and properties
// skipped. Without colours, vertices at identical positions are merged
// (mergeIdenticalPositions).
Mesh parsePly(std::string_view bytes, const std::string& sourceName);
Mesh parsePly(std::string_view bytes, const std::string& sourceName, ImportSummary& summary);
// ASCII STL: any number of solids (empty ones add nothing) of facets with 3 or more
// vertices each; keywords in any case; vertices at identical positions merged.
Mesh parseAsciiStl(std::string_view text, const std::string& sourceName, ImportSummary& summary);

// Merges vertices at exactly the same position (colours are ignored: call it on an
// uncoloured mesh), keeping the first of each and renumbering the triangles.
void mergeIdenticalPositions(Mesh& mesh);

// PLY (parsePly, after the budget check) and STL: an ASCII STL goes to parseAsciiStl, a
// binary one (84 + 50 x count bytes) to assimp with aiProcess_Triangulate |
// aiProcess_JoinIdenticalVertices; vertices at identical positions are then merged so that
// STL's per-face vertices become one shared vertex. Colours from the first colour set. The
// file's declared counts are checked against its size and the memory budget before assimp
// reads it, and what assimp read is validated before its post-processing.
Mesh importWithAssimp(const std::string& path, ImportSummary& summary);

// glTF 2.0, .gltf (with its buffers: files beside it or data URIs) or .glb, through assimp:
// one part per mesh primitive a node places, positions in the scene's frame (the nodes'
// transforms multiplied down the tree; a mirroring one turns the winding back), colours
// COLOR_0 times the material's baseColorFactor; every other material property is ignored,
// with one note in the summary. Buffers are read only from regular files within the memory
// budget.
MeshFile importGltf(const std::string& path);

// The whole file, any bytes, its size checked against the memory budget first. Throws
// InputError(path, "cannot read: " + strerror) when it cannot be opened or read, and
// "cannot read: not a regular file" for a directory, FIFO or device.
std::string readTextFile(const std::string& path);

}  // namespace phongdiff::scene
