// Our own OFF / COFF reader, for the same reasons as the OBJ one: line numbers in
// every message and the file's own vertex numbering.
#include <algorithm>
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

// The next line that has a token (blank and comment-only lines are skipped).
bool nextContentLine(detail::TextLines& lines, std::string_view& line) {
  while (lines.next(line)) {
    std::string_view probe = line;
    if (!nextToken(probe).empty()) return true;
  }
  return false;
}

// At most `most` + 1 tokens, enough to tell "too many": a long line must not become a
// vector 8 times its size.
std::vector<std::string_view> tokens(std::string_view line, std::size_t most = 8) {
  std::vector<std::string_view> out;
  for (std::string_view t = nextToken(line); !t.empty() && out.size() <= most; t = nextToken(line))
    out.push_back(t);
  return out;
}

// The shortest lines that can hold a vertex ("0 0 0\n") and a face ("3 0 1 2\n").
constexpr std::uint64_t kMinVertexLineBytes = 6;
constexpr std::uint64_t kMinFaceLineBytes = 8;
// Vertex indices are unsigned 32-bit in Mesh; 2^28 also keeps the arrays below 20 GiB.
constexpr std::int64_t kMaxCount = std::int64_t(1) << 28;
// Bytes of Mesh per vertex (position, colour, normal: 3 dvec3) and per triangle (uvec3).
constexpr std::uint64_t kBytesPerVertex = 3 * sizeof(glm::dvec3);
constexpr std::uint64_t kBytesPerTriangle = sizeof(glm::uvec3);

// The header's counts are believed only as far as the file can hold them, so that a
// tiny file cannot reserve gigabytes.
void checkHeaderCounts(std::int64_t nv, std::int64_t nf, std::size_t fileBytes,
                       const std::string& file, const std::string& place) {
  if (nv > kMaxCount)
    throw core::InputError(file, place,
                           "header declares " + std::to_string(nv) +
                               " vertices, expected at most " + std::to_string(kMaxCount) +
                               " vertices");
  if (nf > kMaxCount)
    throw core::InputError(file, place,
                           "header declares " + std::to_string(nf) + " faces, expected at most " +
                               std::to_string(kMaxCount) + " faces");
  // +1: the last line may lack its newline.
  const std::uint64_t need = static_cast<std::uint64_t>(nv) * kMinVertexLineBytes +
                             static_cast<std::uint64_t>(nf) * kMinFaceLineBytes;
  if (need > fileBytes + 1)
    throw core::InputError(file, place,
                           "header declares " + std::to_string(nv) + " vertices and " +
                               std::to_string(nf) + " faces, at least " + std::to_string(need) +
                               " bytes; expected counts that fit the file's " +
                               std::to_string(fileBytes) +
                               " bytes (a vertex line takes at least 6, a face line 8)");
  // One triangle per face: polygons add more, but at most one per 2 bytes of the file.
  core::MemoryBudget::require(
      core::MemoryBudget::product(static_cast<std::uint64_t>(nv), kBytesPerVertex) +
          core::MemoryBudget::product(static_cast<std::uint64_t>(nf), kBytesPerTriangle),
      "the mesh (" + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces)", file,
      place);
}

}  // namespace

Mesh parseOff(std::string_view text, const std::string& file) {
  ImportSummary summary;
  return parseOff(text, file, summary);
}

Mesh parseOff(std::string_view text, const std::string& file, ImportSummary& summary) {
  detail::TextLines lines(text);
  std::string_view line;
  if (!nextContentLine(lines, line))
    throw core::InputError(file, "line 1", "expected the header 'OFF' or 'COFF'");
  std::vector<std::string_view> header = tokens(line);
  const bool coff = header[0].starts_with("COFF");
  const bool off = coff || header[0].starts_with("OFF");
  const std::string_view glued = off ? header[0].substr(coff ? 4 : 3) : std::string_view();
  if (!off || glued.find_first_not_of("0123456789") != std::string_view::npos)
    throw core::InputError(file, lines.place(),
                           "expected the header 'OFF' or 'COFF', got " + quoted(header[0]));
  // Some writers glue the vertex count to the keyword ("OFF8 6 12").
  if (glued.empty())
    header.erase(header.begin());
  else
    header[0] = glued;
  if (header.empty()) {  // the counts are usually on their own line
    if (!nextContentLine(lines, line))
      throw core::InputError(file, lines.place(), "expected 'vertices faces edges' counts");
    header = tokens(line);
  }
  const auto nv = header.size() >= 2 ? parseInt(header[0]) : std::nullopt;
  const auto nf = header.size() >= 2 ? parseInt(header[1]) : std::nullopt;
  if (!nv || !nf || *nv < 0 || *nf < 0 || header.size() > 3)
    throw core::InputError(file, lines.place(), "expected 'vertices faces [edges]' counts");
  checkHeaderCounts(*nv, *nf, text.size(), file, lines.place());

  Mesh mesh;
  mesh.positions.reserve(static_cast<std::size_t>(*nv));
  bool anyColor = false;
  for (std::int64_t i = 0; i < *nv; ++i) {
    if (!nextContentLine(lines, line))
      throw core::InputError(
          file, lines.place(),
          "expected " + std::to_string(*nv) + " vertices, file ends after " + std::to_string(i));
    const std::vector<std::string_view> t = tokens(line);
    // x y z, optionally r g b [a]; COFF always has the colour.
    const bool sizeOk =
        coff ? (t.size() == 6 || t.size() == 7) : (t.size() == 3 || t.size() == 6 || t.size() == 7);
    if (!sizeOk)
      throw core::InputError(file, lines.place(),
                             coff ? "expected x y z r g b [a]" : "expected x y z [r g b [a]]");
    double v[7] = {};
    bool integral = true;  // colours written as integers are 0..255, as floats 0..1
    for (std::size_t k = 0; k < t.size(); ++k) {
      const auto x = parseDouble(t[k]);
      if (!x)
        throw core::InputError(file, lines.place(),
                               "expected a finite number, got " + quoted(t[k]));
      v[k] = *x;
      if (k >= 3 && !parseInt(t[k])) integral = false;
    }
    mesh.positions.emplace_back(v[0], v[1], v[2]);
    if (t.size() >= 6) {
      const double scale = integral ? 1.0 / 255.0 : 1.0;
      const glm::dvec3 c = glm::dvec3(v[3], v[4], v[5]) * scale;
      if (glm::any(glm::lessThan(c, glm::dvec3(0.0))) ||
          glm::any(glm::greaterThan(c, glm::dvec3(1.0))))
        throw core::InputError(
            file, lines.place(),
            "expected colour components as integers 0..255 or numbers in [0, 1]");
      mesh.colors.resize(mesh.positions.size(), glm::dvec3(1.0));
      mesh.colors.back() = c;
      anyColor = true;
    }
  }
  std::vector<unsigned> idx;
  PolygonTriangulator triangulator;
  for (std::int64_t i = 0; i < *nf; ++i) {
    if (!nextContentLine(lines, line))
      throw core::InputError(
          file, lines.place(),
          "expected " + std::to_string(*nf) + " faces, file ends after " + std::to_string(i));
    std::string_view rest = line;
    const auto k = parseInt(nextToken(rest));
    // An index takes at least 2 bytes ("0 "): k is held to the line before idx grows.
    if (!k || *k < 3 || static_cast<std::uint64_t>(*k) > (rest.size() + 1) / 2)
      throw core::InputError(file, lines.place(), "expected a face 'k i1 .. ik' with k >= 3");
    idx.clear();
    for (std::int64_t c = 1; c <= *k; ++c) {
      const std::string_view token = nextToken(rest);
      if (token.empty())
        throw core::InputError(file, lines.place(), "expected a face 'k i1 .. ik' with k >= 3");
      const auto j = parseInt(token);
      if (!j || *j < 0 || *j >= *nv)
        throw core::InputError(file, lines.place(),
                               "vertex index " + std::string(token.substr(0, 40)) +
                                   " out of range (expected 0.." + std::to_string(*nv - 1) + ")");
      idx.push_back(static_cast<unsigned>(*j));
    }
    // Anything after the indices is a face colour, which we do not use.
    triangulator.triangulate(mesh.positions, idx, mesh.triangles, summary);
  }
  if (anyColor) mesh.colors.resize(mesh.positions.size(), glm::dvec3(1.0));
  return mesh;
}

}  // namespace phongdiff::scene
