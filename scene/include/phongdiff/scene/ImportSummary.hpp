#pragma once
// What a mesh file held that is not drawn as it stands (docs/scene.md, "What the readers
// count"): polygons triangulated, faces dropped, points and lines ignored, and notes such
// as glTF's PBR materials. The loader adds up every file mesh of a scene; check prints it
// and writes it into metrics.json.
#include <cstdint>
#include <string>
#include <vector>

namespace phongdiff::scene {

struct ImportSummary {
  std::uint64_t polygons = 0;    // faces of 4 or more corners, triangulated
  std::uint64_t nonPlanar = 0;   // of those, off their best-fit plane (triangulated in it)
  std::uint64_t fallbacks = 0;   // of those, no simple outline in that plane: fanned
  std::uint64_t degenerate = 0;  // faces dropped: zero area or fewer than 3 distinct corners
  std::uint64_t points = 0;      // point elements ignored
  std::uint64_t lines = 0;       // line elements ignored
  std::vector<std::string> notes;

  void add(const ImportSummary& other);
  void note(const std::string& text);  // once: a note already there is not repeated
  // Nothing to say: no polygon, no face dropped, nothing ignored, no note.
  bool empty() const;
  // One line per kind of thing, e.g. "3 polygons triangulated (1 non-planar: in its
  // best-fit plane)", "2 degenerate faces dropped", "4 lines ignored", then the notes.
  std::vector<std::string> describe() const;
};

}  // namespace phongdiff::scene
