#pragma once
// What a PLY header declares, checked against the file's size before the body is read:
// a header's counts are believed only as far as the file can hold them.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "phongdiff/scene/ImportSummary.hpp"
#include "phongdiff/scene/Scene.hpp"

namespace phongdiff::scene::detail {

struct PlyCounts {
  std::uint64_t vertices = 0;
  std::uint64_t faces = 0;  // and the most triangles the 'tristrips' can give
};

struct PlyScalar {
  std::uint64_t bytes = 0;  // 1, 2, 4 or 8
  bool isSigned = false;
  bool isFloat = false;
};

// A scalar `item`, or a list whose `count` comes first.
struct PlyProperty {
  std::string name;
  bool list = false;
  PlyScalar count;
  PlyScalar item;
};

struct PlyElement {
  std::string name;
  std::vector<PlyProperty> properties;
  std::uint64_t count = 0;
  std::uint64_t minBytes = 0;  // binary: the smallest instance (lists empty)
  int line = 0;                // of its 'element' line
};

enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyLayout {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  std::size_t bodyStart = 0;  // byte offset of the body in the file
  int bodyLine = 0;           // line number of the body's first line
  PlyCounts counts;
};

// Parses the header at the start of `bytes` (the whole file) and checks that the body can
// hold every element it declares: a binary element takes at least the bytes of its
// properties (a list at least its count), an ASCII one at least 2 ("0\n"); every list
// count is walked. Throws InputError naming `path`, the place and what was expected.
PlyLayout checkPlyHeader(std::string_view bytes, const std::string& path);

// The mesh of `bytes` (the whole file) laid out as `layout`, returned by checkPlyHeader;
// polygons triangulated, points, lines and degenerate faces counted in `summary`.
Mesh readPlyBody(const PlyLayout& layout, std::string_view bytes, const std::string& path,
                 ImportSummary& summary);

}  // namespace phongdiff::scene::detail
