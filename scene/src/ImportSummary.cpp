#include "phongdiff/scene/ImportSummary.hpp"

#include <algorithm>

namespace phongdiff::scene {

namespace {

std::string count(std::uint64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

void ImportSummary::add(const ImportSummary& other) {
  polygons += other.polygons;
  nonPlanar += other.nonPlanar;
  fallbacks += other.fallbacks;
  degenerate += other.degenerate;
  points += other.points;
  lines += other.lines;
  for (const std::string& n : other.notes) note(n);
}

void ImportSummary::note(const std::string& text) {
  if (std::find(notes.begin(), notes.end(), text) == notes.end()) notes.push_back(text);
}

bool ImportSummary::empty() const {
  return polygons == 0 && degenerate == 0 && points == 0 && lines == 0 && notes.empty();
}

std::vector<std::string> ImportSummary::describe() const {
  std::vector<std::string> out;
  if (polygons > 0) {
    std::string line = count(polygons, "polygon", "polygons") + " triangulated";
    std::vector<std::string> special;
    if (nonPlanar > 0)
      special.push_back(std::to_string(nonPlanar) + " non-planar: in the best-fit plane");
    if (fallbacks > 0) special.push_back(std::to_string(fallbacks) + " not simple there: fanned");
    for (std::size_t i = 0; i < special.size(); ++i)
      line += (i == 0 ? " (" : "; ") + special[i] + (i + 1 == special.size() ? ")" : "");
    out.push_back(line);
  }
  if (degenerate > 0)
    out.push_back(count(degenerate, "degenerate face", "degenerate faces") +
                  " dropped (zero area or a repeated corner)");
  if (points > 0 || lines > 0) {
    std::string line;
    if (points > 0) line = count(points, "point", "points");
    if (lines > 0) line += (line.empty() ? "" : " and ") + count(lines, "line", "lines");
    out.push_back(line + " ignored");
  }
  out.insert(out.end(), notes.begin(), notes.end());
  return out;
}

}  // namespace phongdiff::scene
