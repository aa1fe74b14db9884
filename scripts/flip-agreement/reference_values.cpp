// The per-pixel side of scripts/flip-agreement.py: runs NVIDIA's reference FLIP (FLIP.h and
// its tool's image loader and pooling, from a checkout of github.com/NVlabs/flip given at
// compile time; nothing of it is in this repository) on one pair, and compares its per-pixel
// values with another implementation's, read from a float EXR whose first channel holds them.
// Usage:
//   reference_values REF TEST OUT.raw [--ppd P] [--tone-mapper aces|hable|reinhard]
//                    [--mode ldr|hdr] [--ours OURS.exr]
// The mode follows the tool (HDR when REF ends in .exr) unless --mode says otherwise; PNGs are
// decoded from sRGB as the tool decodes them. OUT.raw: int32 width, int32 height, then
// width*height float32, row 0 first. Prints one JSON object: the pooled figures as the tool
// computes them and, with --ours, the share of pixels within 1e-3 and the largest difference.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "FLIP.h"
#include "tool/imagehelpers.h"
#include "tool/pooling.h"

// A JSON number, or null for NaN and the infinities.
std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s REF TEST OUT.raw [--ppd P] [--tone-mapper T]\n", argv[0]);
    return 2;
  }
  FLIP::Parameters parameters;
  std::string ours, mode;
  for (int i = 4; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--ppd") == 0) parameters.PPD = std::stof(argv[i + 1]);
    if (std::strcmp(argv[i], "--tone-mapper") == 0) parameters.tonemapper = argv[i + 1];
    if (std::strcmp(argv[i], "--ours") == 0) ours = argv[i + 1];
    if (std::strcmp(argv[i], "--mode") == 0) mode = argv[i + 1];
  }
  const std::string refPath = argv[1];
  const bool exr = refPath.size() > 4 && refPath.substr(refPath.size() - 4) == ".exr";
  const bool hdr = mode.empty() ? exr : mode == "hdr";
  FLIP::image<FLIP::color3> ref, test;
  if (!ImageHelpers::load(ref, argv[1]) || !ImageHelpers::load(test, argv[2])) {
    std::fprintf(stderr, "cannot load\n");
    return 2;
  }
  if (ref.getWidth() != test.getWidth() || ref.getHeight() != test.getHeight()) {
    std::fprintf(stderr, "sizes differ\n");
    return 2;
  }
  if (!exr) {
    ref.sRGBToLinearRGB();
    test.sRGBToLinearRGB();
  }
  const int w = ref.getWidth(), h = ref.getHeight();
  FLIP::image<float> map(w, h, 0.0f), exposureMap(w, h);
  FLIP::evaluate(ref, test, hdr, parameters, map, exposureMap);
  FLIPPooling::pooling<float> pooled(100);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) pooled.update(x, y, map.get(x, y));
  std::FILE* out = std::fopen(argv[3], "wb");
  std::fwrite(&w, 4, 1, out);
  std::fwrite(&h, 4, 1, out);
  std::fwrite(map.getHostData(), 4, static_cast<std::size_t>(w) * h, out);
  std::fclose(out);
  std::printf(
      "{\"mode\": \"%s\", \"ppd\": %s, \"mean\": %s, \"weighted_median\": %s, "
      "\"weighted_q1\": %s, \"weighted_q3\": %s, \"min\": %s, \"max\": %s",
      hdr ? "hdr" : "ldr", number(parameters.PPD).c_str(), number(pooled.getMean()).c_str(),
      number(pooled.getPercentile(0.5f, true)).c_str(),
      number(pooled.getPercentile(0.25f, true)).c_str(),
      number(pooled.getPercentile(0.75f, true)).c_str(), number(pooled.getMinValue()).c_str(),
      number(pooled.getMaxValue()).c_str());
  if (hdr)
    std::printf(", \"exposures\": {\"start\": %s, \"stop\": %s, \"count\": %d}",
                number(parameters.startExposure).c_str(), number(parameters.stopExposure).c_str(),
                parameters.numExposures);
  std::printf(", \"histogram\": [");
  for (std::size_t b = 0; b < pooled.getHistogram().size(); ++b)
    std::printf("%s%zu", b ? ", " : "", pooled.getHistogram().getBucketValue(b));
  std::printf("]");
  if (!ours.empty()) {
    // Another implementation's values: an EXR whose first channel holds them.
    EXRVersion version;
    EXRHeader header;
    EXRImage image;
    InitEXRHeader(&header);
    InitEXRImage(&image);
    const char* err = nullptr;
    if (ParseEXRVersionFromFile(&version, ours.c_str()) != TINYEXR_SUCCESS ||
        ParseEXRHeaderFromFile(&header, &version, ours.c_str(), &err) != TINYEXR_SUCCESS ||
        LoadEXRImageFromFile(&image, &header, ours.c_str(), &err) != TINYEXR_SUCCESS ||
        image.width != w || image.height != h || header.pixel_types[0] != TINYEXR_PIXELTYPE_FLOAT) {
      std::printf(", \"ours_error\": \"cannot read %s\"}\n", ours.c_str());
      return 3;
    }
    const float* v = reinterpret_cast<const float*>(image.images[0]);
    long within = 0, n = static_cast<long>(w) * h, worstAt = 0;
    double worst = 0.0, sum = 0.0;
    for (long i = 0; i < n; ++i) {
      const double d = std::fabs(double(v[i]) - double(map.getHostData()[i]));
      if (d <= 1e-3) ++within;
      if (!(d <= worst)) {
        worst = d;
        worstAt = i;
      }
      sum += d;
    }
    std::printf(
        ", \"pixels\": %ld, \"within_1e-3\": %ld, \"share_within_1e-3\": %.9g, "
        "\"max_abs_diff\": %.9g, \"max_abs_diff_at\": [%ld, %ld], \"mean_abs_diff\": %.9g",
        n, within, double(within) / n, worst, worstAt % w, worstAt / w, sum / n);
    std::printf(", \"worst_values\": [%.9g, %.9g]", v[worstAt], map.getHostData()[worstAt]);
  }
  std::printf("}\n");
  return 0;
}
