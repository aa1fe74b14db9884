// Our own OBJ reader: errors name the line, and the file's vertex indices are kept
// as they are (assimp would renumber them and cannot report lines).
#include <array>
#include <vector>

#include "TextLines.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "phongdiff/scene/PolygonTriangulator.hpp"

namespace phongdiff::scene {

using detail::nextToken;
using detail::parseDouble;
using detail::parseInt;
using detail::quoted;

namespace {

constexpr const char* kCornerForms =
    "expected a face corner i, i/t, i/t/n or i//n (integers; t and n may be left empty, as "
    "in 1// or 2/2/), got ";

// Vertex index of one face corner "i", "i/t", "i/t/n" or "i//n", 0-based. The texture and
// normal parts are ignored; each may be empty ("1/", "1//", "1/2/"), which the files of
// several exporters write, and must otherwise be an integer.
unsigned cornerIndex(std::string_view corner, std::size_t vertexCount, const std::string& file,
                     const detail::TextLines& lines) {
  const std::size_t slash = corner.find('/');
  const std::string_view head = corner.substr(0, slash);
  bool ok = true;
  if (slash != std::string_view::npos) {
    const std::string_view rest = corner.substr(slash + 1);
    const std::size_t slash2 = rest.find('/');
    const std::string_view t = rest.substr(0, slash2);
    const std::string_view n =
        slash2 == std::string_view::npos ? std::string_view() : rest.substr(slash2 + 1);
    ok = (t.empty() || parseInt(t)) && (n.empty() || parseInt(n));  // "1/2/3/4": n is "3/4"
  }
  const auto i = parseInt(head);
  if (!ok || !i) throw core::InputError(file, lines.place(), kCornerForms + quoted(corner));
  // Negative indices count back from the last vertex defined so far.
  const std::int64_t n = static_cast<std::int64_t>(vertexCount);
  const std::int64_t index = *i > 0 ? *i - 1 : n + *i;
  if (*i == 0 || index < 0 || index >= n)
    throw core::InputError(file, lines.place(),
                           "vertex index " + std::string(head) + " out of range (" +
                               std::to_string(n) + " vertices defined so far; expected 1.." +
                               std::to_string(n) + " or -1..-" + std::to_string(n) + ")");
  return static_cast<unsigned>(index);
}

// One "v" statement: x y z, x y z w (w, the weight of rational curves and surfaces, means
// nothing to a polygon and is ignored) or x y z r g b (colours in [0, 1]).
void readVertex(std::string_view line, Mesh& mesh, const std::string& file,
                const detail::TextLines& lines) {
  std::array<double, 6> v{};
  std::size_t count = 0;
  for (std::string_view tok = nextToken(line); !tok.empty(); tok = nextToken(line)) {
    const auto x = parseDouble(tok);
    if (!x)
      throw core::InputError(file, lines.place(),
                             "expected a finite number after 'v', got " + quoted(tok));
    if (count == v.size()) {
      ++count;
      break;
    }
    v[count++] = *x;
  }
  if (count != 3 && count != 4 && count != 6)
    throw core::InputError(file, lines.place(),
                           "expected 3 (x y z), 4 (x y z w) or 6 (x y z r g b) numbers after 'v'");
  mesh.positions.emplace_back(v[0], v[1], v[2]);
  if (count != 6) return;
  for (std::size_t k = 3; k < 6; ++k)
    if (v[k] < 0.0 || v[k] > 1.0)
      throw core::InputError(file, lines.place(), "expected vertex colour components in [0, 1]");
  // Vertices before the first coloured one are white.
  mesh.colors.resize(mesh.positions.size(), glm::dvec3(1.0));
  mesh.colors.back() = glm::dvec3(v[3], v[4], v[5]);
}

// OBJ has no counts to check, but its mesh is bounded by the file: the densest
// statements are "v 0 0 0\n" (8 bytes: a position, which a growing vector may hold
// twice, a colour and a normal: (48 + 24 + 24) / 8 = 12 bytes per byte) and a polygon's
// further corners (2 bytes each: a 12-byte triangle, held up to twice: 12 per byte), and
// while the largest polygon is triangulated its corners and their scratch (32 bytes per
// corner: 16 per byte) besides, and the copy of a statement continued over lines ('\'):
// its bytes and one more (1 per byte).
constexpr std::uint64_t kMeshBytesPerFileByte = 29;

}  // namespace

Mesh parseObj(std::string_view text, const std::string& file) {
  ImportSummary summary;
  return parseObj(text, file, summary);
}

Mesh parseObj(std::string_view text, const std::string& file, ImportSummary& summary) {
  core::MemoryBudget::require(core::MemoryBudget::product(text.size(), kMeshBytesPerFileByte),
                              "the mesh of a " + std::to_string(text.size()) +
                                  "-byte OBJ (at most 29 bytes per byte of file)",
                              file);
  Mesh mesh;
  detail::TextLines lines(text);
  std::string_view line;
  std::vector<unsigned> corners;
  PolygonTriangulator triangulator;
  while (lines.nextJoined(line)) {
    const std::string_view keyword = nextToken(line);
    if (keyword == "v") {
      readVertex(line, mesh, file, lines);
    } else if (keyword == "f") {
      corners.clear();
      for (std::string_view tok = nextToken(line); !tok.empty(); tok = nextToken(line))
        corners.push_back(cornerIndex(tok, mesh.positions.size(), file, lines));
      // A face of one or two corners encloses nothing: the triangulator drops and counts
      // it as degenerate, as it does "f 1 2 2".
      if (corners.empty())
        throw core::InputError(file, lines.place(), "expected face corners after 'f'");
      triangulator.triangulate(mesh.positions, corners, mesh.triangles, summary);
    } else if (keyword == "p") {
      ++summary.points;
    } else if (keyword == "l") {
      ++summary.lines;
    }
    // vt, vn, o, g, s, usemtl, mtllib, ...: not part of what we render.
  }
  if (!mesh.colors.empty()) mesh.colors.resize(mesh.positions.size(), glm::dvec3(1.0));
  return mesh;
}

}  // namespace phongdiff::scene
