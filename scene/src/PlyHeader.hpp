#pragma once
// What a PLY header declares, read by us before assimp sees the file: assimp believes the
// header's counts and allocates for them, so they are checked against the file's size first.
#include <cstdint>
#include <string>
#include <string_view>

namespace phongdiff::scene::detail {

struct PlyCounts {
  std::uint64_t vertices = 0;
  std::uint64_t faces = 0;
};

// Parses the header at the start of `bytes` (the whole file) and checks that the body can
// hold every element it declares: a binary element takes at least the bytes of its
// properties (a list at least its count), an ASCII one at least 2 ("0\n"). Throws
// InputError naming `path`, the header line and what was expected.
PlyCounts checkPlyHeader(std::string_view bytes, const std::string& path);

}  // namespace phongdiff::scene::detail
