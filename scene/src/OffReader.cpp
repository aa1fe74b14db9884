// Our own OFF / COFF reader, for the same reasons as the OBJ one: line numbers in
// every message and the file's own vertex numbering.
#include <vector>

#include "TextLines.hpp"
#include "phongdiff/scene/InputError.hpp"
#include "phongdiff/scene/MeshImport.hpp"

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

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  for (std::string_view t = nextToken(line); !t.empty(); t = nextToken(line)) out.push_back(t);
  return out;
}

}  // namespace

Mesh parseOff(std::string_view text, const std::string& file) {
  detail::TextLines lines(text);
  std::string_view line;
  if (!nextContentLine(lines, line))
    throw InputError(file, "line 1", "expected the header 'OFF' or 'COFF'");
  std::vector<std::string_view> header = tokens(line);
  const bool coff = header[0] == "COFF";
  if (!coff && header[0] != "OFF")
    throw InputError(file, lines.place(),
                     "expected the header 'OFF' or 'COFF', got " + quoted(header[0]));
  header.erase(header.begin());
  if (header.empty()) {  // the counts are usually on their own line
    if (!nextContentLine(lines, line))
      throw InputError(file, lines.place(), "expected 'vertices faces edges' counts");
    header = tokens(line);
  }
  const auto nv = header.size() >= 2 ? parseInt(header[0]) : std::nullopt;
  const auto nf = header.size() >= 2 ? parseInt(header[1]) : std::nullopt;
  if (!nv || !nf || *nv < 0 || *nf < 0 || header.size() > 3 || *nv > (1 << 28) || *nf > (1 << 28))
    throw InputError(file, lines.place(), "expected 'vertices faces [edges]' counts");

  Mesh mesh;
  mesh.positions.reserve(static_cast<std::size_t>(*nv));
  bool anyColor = false;
  for (std::int64_t i = 0; i < *nv; ++i) {
    if (!nextContentLine(lines, line))
      throw InputError(
          file, lines.place(),
          "expected " + std::to_string(*nv) + " vertices, file ends after " + std::to_string(i));
    const std::vector<std::string_view> t = tokens(line);
    // x y z, optionally r g b [a]; COFF always has the colour.
    const bool sizeOk =
        coff ? (t.size() == 6 || t.size() == 7) : (t.size() == 3 || t.size() == 6 || t.size() == 7);
    if (!sizeOk)
      throw InputError(file, lines.place(),
                       coff ? "expected x y z r g b [a]" : "expected x y z [r g b [a]]");
    double v[7] = {};
    bool integral = true;  // colours written as integers are 0..255, as floats 0..1
    for (std::size_t k = 0; k < t.size(); ++k) {
      const auto x = parseDouble(t[k]);
      if (!x)
        throw InputError(file, lines.place(), "expected a finite number, got " + quoted(t[k]));
      v[k] = *x;
      if (k >= 3 && !parseInt(t[k])) integral = false;
    }
    mesh.positions.emplace_back(v[0], v[1], v[2]);
    if (t.size() >= 6) {
      const double scale = integral ? 1.0 / 255.0 : 1.0;
      const glm::dvec3 c = glm::dvec3(v[3], v[4], v[5]) * scale;
      if (glm::any(glm::lessThan(c, glm::dvec3(0.0))) ||
          glm::any(glm::greaterThan(c, glm::dvec3(1.0))))
        throw InputError(file, lines.place(),
                         "expected colour components as integers 0..255 or numbers in [0, 1]");
      mesh.colors.resize(mesh.positions.size(), glm::dvec3(1.0));
      mesh.colors.back() = c;
      anyColor = true;
    }
  }
  for (std::int64_t i = 0; i < *nf; ++i) {
    if (!nextContentLine(lines, line))
      throw InputError(
          file, lines.place(),
          "expected " + std::to_string(*nf) + " faces, file ends after " + std::to_string(i));
    const std::vector<std::string_view> t = tokens(line);
    const auto k = parseInt(t[0]);
    if (!k || *k < 3 || t.size() < static_cast<std::size_t>(*k) + 1)
      throw InputError(file, lines.place(), "expected a face 'k i1 .. ik' with k >= 3");
    std::vector<unsigned> idx;
    for (std::int64_t c = 1; c <= *k; ++c) {
      const auto j = parseInt(t[static_cast<std::size_t>(c)]);
      if (!j || *j < 0 || *j >= *nv)
        throw InputError(file, lines.place(),
                         "vertex index " + std::string(t[static_cast<std::size_t>(c)]) +
                             " out of range (expected 0.." + std::to_string(*nv - 1) + ")");
      idx.push_back(static_cast<unsigned>(*j));
    }
    // Anything after the indices is a face colour, which we do not use.
    for (std::size_t c = 1; c + 1 < idx.size(); ++c)
      mesh.triangles.emplace_back(idx[0], idx[c], idx[c + 1]);
  }
  if (anyColor) mesh.colors.resize(mesh.positions.size(), glm::dvec3(1.0));
  return mesh;
}

}  // namespace phongdiff::scene
