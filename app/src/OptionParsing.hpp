#pragma once
// Turning command-line words into options; every fault is an InputError naming the option.
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "phongdiff/scene/RenderOptions.hpp"

namespace phongdiff::app {

scene::Shading parseShading(const std::string& s);
scene::Terms parseTerms(const std::string& s);  // "ambient,diffuse,specular", any subset
scene::Interpolation parseInterpolation(const std::string& s);
scene::Visibility parseVisibility(const std::string& s);
scene::Planes parsePlanes(const std::string& s);
scene::Coordinates parseCoordinates(const std::string& s);
scene::GlslPow parseGlslPow(const std::string& s);
std::pair<int, int> parseSize(const std::string& s);  // "WxH"

const char* shadingName(scene::Shading s);

// Fail early (before any rendering) when an output file cannot be written: an
// extension not in the list, or a parent that is not a writable directory.
void checkOutputFile(const std::string& path, std::initializer_list<const char*> extensions);
inline void checkImageOutputPath(const std::string& path) {
  checkOutputFile(path, {".png", ".exr"});
}
// Refuses an output that would overwrite one of the inputs (same file, also through
// a link): the run would destroy what it reads.
void checkNotAnInput(const std::string& output, const std::vector<std::string>& inputs);

// A user's text quoted in a message: at most 40 characters ("1234...(300 characters)").
std::string shortText(const std::string& text);

}  // namespace phongdiff::app
