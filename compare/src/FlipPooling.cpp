#include "FlipPooling.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "HugePages.hpp"

namespace phongdiff::compare {

namespace {

// A float's bits as a key that sorts like the float (negative values reversed below the
// positive ones).
std::uint32_t sortKey(float v) {
  std::uint32_t u = 0;
  std::memcpy(&u, &v, sizeof u);
  return (u & 0x80000000u) ? ~u : u | 0x80000000u;
}
float fromKey(std::uint32_t k) {
  const std::uint32_t u = (k & 0x80000000u) ? k & 0x7fffffffu : ~k;
  float v = 0.0f;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

// The keys of the values in ascending order: least significant digit first, 11 bits a pass,
// a pass skipped where every key has the same digit. Not zero-filled: every key is written.
struct SortedKeys {
  std::unique_ptr<std::uint32_t[]> keys;
  std::size_t n = 0;
};

SortedKeys ascending(const std::vector<float>& values) {
  const std::size_t n = values.size();
  SortedKeys s{std::unique_ptr<std::uint32_t[]>(new std::uint32_t[n]), n};
  std::unique_ptr<std::uint32_t[]> other(new std::uint32_t[n]);
  adviseHugePages(s.keys.get(), n * sizeof(std::uint32_t));
  adviseHugePages(other.get(), n * sizeof(std::uint32_t));
  std::uint32_t* keys = s.keys.get();
  std::uint32_t* spare = other.get();
  std::transform(values.begin(), values.end(), keys, sortKey);
  for (int shift = 0; shift < 32; shift += 11) {
    std::array<std::size_t, 2048> start{};
    for (std::size_t i = 0; i < n; ++i) ++start[(keys[i] >> shift) & 2047u];
    if (*std::max_element(start.begin(), start.end()) == n) continue;  // one digit
    std::size_t sum = 0;
    for (std::size_t& c : start) sum += std::exchange(c, sum);
    for (std::size_t i = 0; i < n; ++i) spare[start[(keys[i] >> shift) & 2047u]++] = keys[i];
    std::swap(keys, spare);
  }
  if (keys != s.keys.get()) s.keys.swap(other);
  return s;
}

// The first value, in ascending order, at which the running float sum exceeds p times the
// total, for p = 1/4, 1/2, 3/4; 0 where none does.
void weightedPercentiles(const std::vector<float>& values, float total, FlipFigures& f) {
  const SortedKeys sorted = ascending(values);
  const float thresholds[3] = {0.25f * total, 0.5f * total, 0.75f * total};
  double* results[3] = {&f.weightedQ1, &f.weightedMedian, &f.weightedQ3};
  for (double* r : results) *r = 0.0;
  int next = 0;
  float running = 0.0f;
  for (std::size_t i = 0; i < sorted.n && next < 3; ++i) {
    const float v = fromKey(sorted.keys[i]);
    running += v;
    while (next < 3 && running > thresholds[next]) *results[next++] = v;
  }
}

}  // namespace

void poolFlipMap(const FlipMap& map, FlipFigures& f, const core::Image* mask) {
  std::vector<float> unmasked;
  if (mask != nullptr) {
    for (std::size_t i = 0; i < map.values.size(); ++i)
      if (!(mask->rgba[4 * i] > 0.5f)) unmasked.push_back(map.values[i]);
  }
  const std::vector<float>& v = mask != nullptr ? unmasked : map.values;
  // The reference's histogram: buckets of 0.01f, in double; a value of 1 joins the last one.
  const double bucket = static_cast<double>(0.01f);
  f.histogram.fill(0);
  float sum = 0.0f;
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (const float x : v) {
    sum += x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
    if (x >= 0.0f && x <= 1.0f)
      ++f.histogram[std::min<std::size_t>(static_cast<std::size_t>(static_cast<double>(x) / bucket),
                                          kFlipHistogramBuckets - 1)];
  }
  if (v.empty()) {  // every pixel masked: nothing to pool
    f.mean = f.weightedMedian = f.weightedQ1 = f.weightedQ3 = f.min = f.max = 0.0;
    return;
  }
  f.mean = sum / static_cast<float>(v.size());
  f.min = lo;
  f.max = hi;
  weightedPercentiles(v, sum, f);
}

}  // namespace phongdiff::compare
