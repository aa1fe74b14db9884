#pragma once
// What `phongdiff info` lists (docs/gl_reference.md, "Platforms and devices"): each GL
// platform of this build, the devices it finds, their driver strings, and whether each
// runs the GL reference (an OpenGL 3.3 core context whose uniform blocks hold the
// lights), tried with a GlRenderer on it.
#include <string>
#include <vector>

#include "phongdiff/gl_reference/GlBackend.hpp"
#include "phongdiff/gl_reference/GlOptions.hpp"

namespace phongdiff::gl_reference {

struct GlDeviceSurvey {
  GlDevice device;     // as GlOptions asks for it (OSMesa: Software)
  std::string detail;  // what it is: "Mesa's software device (...)", a DRM node, ...
  std::string vendor, renderer, version;  // GL_VENDOR, ...; "" when no context could be made
  bool runsReference = false;
  std::string problem;  // why it does not, or "" when it does
};

struct GlPlatformSurvey {
  GlPlatform platform = GlPlatform::Egl;
  bool builtIn = false;
  std::string library;     // the shared library it opens
  std::string problem;     // why the platform cannot run at all, or ""
  std::string extensions;  // EGL's client extensions ("" for OSMesa)
  std::vector<GlDeviceSurvey> devices;
};

// OSMesa, then EGL: its enumerated devices, then the surfaceless platform when EGL has it.
// Mesa's software devices are tried with `backend`. Creates contexts (and so gallium
// screens) in this process: a command of its own.
std::vector<GlPlatformSurvey> surveyGl(GlBackend backend);

}  // namespace phongdiff::gl_reference
