// Our own ASCII STL reader: errors name the line, solids without facets are skipped, and
// every text encoding is read (assimp's reader refused an empty solid beside a real one).
// Binary STL stays with assimp (AssimpImport.cpp).
#include <algorithm>
#include <array>
#include <cctype>
#include <vector>

#include "TextLines.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"
#include "phongdiff/scene/MeshImport.hpp"
#include "phongdiff/scene/PolygonTriangulator.hpp"

namespace phongdiff::scene {

namespace {

using detail::quoted;

// Whitespace-separated words with the line each is on; the rest of a line can be skipped
// (a solid's name).
class Words {
 public:
  explicit Words(std::string_view text) : text_(text) {}

  // The next word, empty at the end of the text.
  std::string_view next() {
    while (pos_ < text_.size() && (detail::isSpace(text_[pos_]) || text_[pos_] == '\n')) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !detail::isSpace(text_[pos_]) && text_[pos_] != '\n') ++pos_;
    return text_.substr(start, pos_ - start);
  }
  void skipLine() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  std::string place() const { return "line " + std::to_string(line_); }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

bool is(std::string_view word, std::string_view keyword) {
  return word.size() == keyword.size() &&
         std::equal(word.begin(), word.end(), keyword.begin(), [](char a, char b) {
           return std::tolower(static_cast<unsigned char>(a)) == b;
         });
}

class AsciiStl {
 public:
  AsciiStl(std::string_view text, const std::string& file, ImportSummary& summary)
      : words_(text), file_(file), summary_(summary) {}

  Mesh read() {
    std::string_view w = words_.next();
    if (!is(w, "solid")) fail("expected 'solid'" + got(w));
    while (!w.empty()) {
      if (!is(w, "solid")) fail("expected 'solid' or the end of the file" + got(w));
      words_.skipLine();  // the solid's name
      readSolid();
      w = words_.next();
    }
    mergeIdenticalPositions(mesh_);
    return std::move(mesh_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw core::InputError(file_, words_.place(), what);
  }
  static std::string got(std::string_view w) {
    return w.empty() ? ", file ends" : ", got " + quoted(w.substr(0, 40));
  }
  void expect(const char* keyword) {
    const std::string_view w = words_.next();
    if (!is(w, keyword)) fail(std::string("expected '") + keyword + "'" + got(w));
  }
  double number(const char* what) {
    const std::string_view w = words_.next();
    const auto x = detail::parseDouble(w);
    if (!x) fail(std::string("expected ") + what + " (a finite number)" + got(w));
    return *x;
  }

  void readSolid() {
    for (;;) {
      const std::string_view w = words_.next();
      if (is(w, "endsolid")) {
        words_.skipLine();
        return;
      }
      if (!is(w, "facet")) fail("expected 'facet' or 'endsolid'" + got(w));
      readFacet();
    }
  }

  void readFacet() {
    expect("normal");  // the facet normal is not used: the loader computes its own
    for (int k = 0; k < 3; ++k) number("a facet normal component");
    expect("outer");
    expect("loop");
    corners_.clear();
    for (;;) {
      const std::string_view w = words_.next();
      if (is(w, "endloop")) break;
      if (!is(w, "vertex")) fail("expected 'vertex' or 'endloop'" + got(w));
      const double x = number("a vertex coordinate"), y = number("a vertex coordinate"),
                   z = number("a vertex coordinate");
      corners_.push_back(static_cast<unsigned>(mesh_.positions.size()));
      mesh_.positions.emplace_back(x, y, z);
    }
    if (corners_.size() < 3)
      fail("expected at least 3 vertices in a facet, got " + std::to_string(corners_.size()));
    expect("endfacet");
    triangulator_.triangulate(mesh_.positions, corners_, mesh_.triangles, summary_);
  }

  Words words_;
  const std::string& file_;
  ImportSummary& summary_;
  Mesh mesh_;
  std::vector<unsigned> corners_;
  PolygonTriangulator triangulator_;
};

// The shortest facet, "facet normal 0 0 0 outer loop vertex 0 0 0 vertex 0 0 0 vertex 0 0 0
// endloop endfacet", is 80 bytes; it makes 3 positions (24 bytes each, held up to twice, and
// a merge map entry of about 64): about 7 bytes per byte of the file, 8 with its normals.
constexpr std::uint64_t kMeshBytesPerFileByte = 8;

}  // namespace

Mesh parseAsciiStl(std::string_view text, const std::string& file, ImportSummary& summary) {
  core::MemoryBudget::require(core::MemoryBudget::product(text.size(), kMeshBytesPerFileByte),
                              "the mesh of a " + std::to_string(text.size()) +
                                  "-byte ASCII STL (at most 8 bytes per byte of file)",
                              file);
  return AsciiStl(text, file, summary).read();
}

}  // namespace phongdiff::scene
