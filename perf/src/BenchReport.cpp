#include "phongdiff/perf/BenchReport.hpp"

#include <sstream>

#include "phongdiff/core/TextFormat.hpp"

namespace phongdiff::perf {

namespace {

using nlohmann::json;

// The llvmpipe row's median in a case, 0 without one.
double llvmpipeMs(const CaseResult& c) {
  for (std::size_t i = 0; i < c.specs.size(); ++i)
    if (c.specs[i].isLlvmpipe() && c.rows[i].error.empty()) return c.rows[i].times.medianMs;
  return 0.0;
}

json rowJson(const CaseResult& c, std::size_t i) {
  const RowSpec& s = c.specs[i];
  const RowResult& r = c.rows[i];
  json j = {
      {"label", s.label()},
      {"renderer", s.renderer},
      {"backend", s.backend},
      {"threads", s.options.threads},
      {"planes", s.options.planes == scene::Planes::Precise ? "precise" : "llvmpipe"},
      {"visibility", s.options.visibility == scene::Visibility::Painter ? "painter" : "zbuffer"},
      {"interpolation",
       s.options.interpolation == scene::Interpolation::Affine ? "affine" : "perspective"}};
  if (!r.error.empty()) {
    j["error"] = r.error;
    return j;
  }
  j["description"] = r.description;
  for (const auto& [key, value] : r.provenance) j[key] = value;
  j["times"] = r.times.toJson();
  j["prepare_ms"] = r.prepareMs;
  const double ref = llvmpipeMs(c);
  j["time_vs_llvmpipe"] = ref > 0.0 ? json(r.times.medianMs / ref) : json();
  j["peak_rss_bytes"] = r.peakRssBytes;
  j["within_memory_bound"] = r.peakRssBytes < c.memoryBoundBytes;
  j["vs_oracle"] = r.vsOracle ? r.vsOracle->toJson() : json();
  j["vs_llvmpipe"] = r.vsLlvmpipe ? r.vsLlvmpipe->toJson() : json();
  return j;
}

std::string optionalNumber(const char* format, const std::optional<double>& v, const char* none) {
  return v ? core::formatText(format, *v) : none;
}

std::string csvText(std::string s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

double mib(std::uint64_t bytes) {
  return static_cast<double>(bytes) / (1024.0 * 1024.0);
}

}  // namespace

json benchJson(const BenchResult& result) {
  json cases = json::array();
  for (const CaseResult& c : result.cases) {
    json rows = json::array();
    for (std::size_t i = 0; i < c.rows.size(); ++i) rows.push_back(rowJson(c, i));
    cases.push_back({{"group", c.group},
                     {"name", c.name},
                     {"scene_file", c.sceneFile},
                     {"shading", shadingWord(c.shading)},
                     {"triangles", c.triangles},
                     {"width", c.width},
                     {"height", c.height},
                     {"pixels", static_cast<long>(c.width) * c.height},
                     {"memory_bound_bytes", c.memoryBoundBytes},
                     {"rows", rows}});
  }
  return {{"machine", result.machine}, {"threads", result.threads}, {"frames", result.frames},
          {"warmup", result.warmup},   {"plots", result.plots},     {"cases", cases}};
}

std::string benchCsv(const BenchResult& result) {
  std::ostringstream out;
  out << "group,case,shading,triangles,width,height,row,renderer,backend,threads,planes,"
         "visibility,interpolation,frames,median_ms,p25_ms,p75_ms,min_ms,max_ms,prepare_ms,"
         "time_vs_llvmpipe,psnr_vs_oracle_db,max_vs_oracle,same_triangle_psnr_vs_oracle_db,"
         "psnr_vs_llvmpipe_db,max_vs_llvmpipe,same_triangle_psnr_vs_llvmpipe_db,peak_rss_mib,"
         "memory_bound_mib,description,error\n";
  for (const CaseResult& c : result.cases) {
    const double ref = llvmpipeMs(c);
    for (std::size_t i = 0; i < c.rows.size(); ++i) {
      const RowSpec& s = c.specs[i];
      const RowResult& r = c.rows[i];
      const json j = rowJson(c, i);
      out << c.group << ',' << csvText(c.name) << ',' << shadingWord(c.shading) << ','
          << c.triangles << ',' << c.width << ',' << c.height << ',' << csvText(s.label()) << ','
          << s.renderer << ',' << s.backend << ',' << s.options.threads << ','
          << j["planes"].get<std::string>() << ',' << j["visibility"].get<std::string>() << ','
          << j["interpolation"].get<std::string>() << ',';
      if (!r.error.empty()) {
        out << ",,,,,,,,,,,,,,,,," << csvText(r.error) << '\n';
        continue;
      }
      const auto errors = [](const std::optional<ErrorFigures>& e) {
        if (!e) return std::string(",,");
        return optionalNumber("%.3f", e->psnrDb, "inf") + ',' +
               core::formatText("%.6g", e->maxAbsError) + ',' +
               (e->ids ? optionalNumber("%.3f", e->sameTrianglePsnrDb, "inf") : "");
      };
      out << r.times.frames << ',' << core::formatText("%.4f", r.times.medianMs) << ','
          << core::formatText("%.4f", r.times.p25Ms) << ','
          << core::formatText("%.4f", r.times.p75Ms) << ','
          << core::formatText("%.4f", r.times.minMs) << ','
          << core::formatText("%.4f", r.times.maxMs) << ',' << core::formatText("%.3f", r.prepareMs)
          << ',' << (ref > 0.0 ? core::formatText("%.4f", r.times.medianMs / ref) : "") << ','
          << errors(r.vsOracle) << ',' << errors(r.vsLlvmpipe) << ','
          << core::formatText("%.1f", mib(r.peakRssBytes)) << ','
          << core::formatText("%.1f", mib(c.memoryBoundBytes)) << ',' << csvText(r.description)
          << ",\n";
    }
  }
  return out.str();
}

std::string benchMarkdown(const BenchResult& result) {
  std::ostringstream out;
  const json& m = result.machine;
  out << "# phongdiff bench\n\n"
      << "Machine: " << m.value("cpu", "?") << ", " << m.value("hardware_threads", 0)
      << " hardware threads, software built for " << m.value("isa", "?") << " ("
      << m.value("software", std::string("no software row ran"))
      << "); GL: " << m.value("gl", std::string("(no llvmpipe row ran)"))
      << ". Threads N = " << result.threads << " (software rows and LP_NUM_THREADS), "
      << result.warmup << " warm-up frame(s), up to " << result.frames
      << " timed frames per row; times are medians, ± half the interquartile range.\n\n"
      << "PSNR in dB over all pixels; \"same tri\": over the pixels both drew from the same "
         "triangle; \"—\": not compared (the reference itself); inf: identical colours.\n";
  for (const CaseResult& c : result.cases) {
    out << "\n## " << c.name << ", " << shadingWord(c.shading) << " (" << c.triangles
        << " triangles, " << c.width << "x" << c.height << ")\n\n"
        << "| row | ms | × llvmpipe | PSNR vs oracle | max vs oracle | same tri vs oracle | "
           "PSNR vs llvmpipe | max vs llvmpipe | peak RSS MiB |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    const double ref = llvmpipeMs(c);
    for (std::size_t i = 0; i < c.rows.size(); ++i) {
      const RowResult& r = c.rows[i];
      out << "| " << c.specs[i].label() << " | ";
      if (!r.error.empty()) {
        out << "failed: " << r.error << " | | | | | | | | |\n";
        continue;
      }
      const auto psnr = [](const std::optional<ErrorFigures>& e, bool sameTriangle) {
        if (!e) return std::string("—");
        if (sameTriangle && !e->ids) return std::string("no ids");
        return optionalNumber("%.2f", sameTriangle ? e->sameTrianglePsnrDb : e->psnrDb, "inf");
      };
      const auto maxError = [](const std::optional<ErrorFigures>& e) {
        return e ? core::formatText("%.3g", e->maxAbsError) : std::string("—");
      };
      out << core::formatText("%.2f", r.times.medianMs) << " ± "
          << core::formatText("%.2f", r.times.iqrMs() / 2) << " | "
          << (ref > 0.0 ? core::formatText("%.2f", r.times.medianMs / ref) : "") << " | "
          << psnr(r.vsOracle, false) << " | " << maxError(r.vsOracle) << " | "
          << psnr(r.vsOracle, true) << " | " << psnr(r.vsLlvmpipe, false) << " | "
          << maxError(r.vsLlvmpipe) << " | " << core::formatText("%.0f", mib(r.peakRssBytes))
          << (r.peakRssBytes < c.memoryBoundBytes ? "" : " (above bound)") << " |\n";
    }
    out << "\nMemory bound (mesh + 2 × framebuffer + 64 MiB): "
        << core::formatText("%.0f", mib(c.memoryBoundBytes)) << " MiB.\n";
  }
  if (!result.plots.empty()) {
    out << "\n## Plots\n\n";
    for (const std::string& p : result.plots) out << "![" << p << "](" << p << ")\n";
  }
  return out.str();
}

}  // namespace phongdiff::perf
