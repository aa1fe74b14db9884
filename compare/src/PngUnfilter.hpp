#pragma once
// PNG's five row filters undone in place (PNG spec, section 9: None, Sub, Up, Average,
// Paeth), for 8-bit samples of 1 to 4 bytes per pixel. Each is the spec's byte arithmetic
// modulo 256, so every row comes out as libpng's does; Sub and Up, the filters of most
// large files, go 16 bytes at a time.
#include <cstddef>
#include <cstdint>

namespace phongdiff::compare {

// `row` (n bytes, the filter byte already removed) is unfiltered in place; `prior` is the
// row above, unfiltered (all zero for the first row). Returns false for a filter type
// above 4, which the spec does not define (the row is then left as it was).
bool unfilterPngRow(int filter, int bytesPerPixel, std::uint8_t* row, const std::uint8_t* prior,
                    std::size_t n);

}  // namespace phongdiff::compare
