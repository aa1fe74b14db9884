#include "InfoCommand.hpp"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "OptionParsing.hpp"
#include "phongdiff/core/Failure.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/gl_reference/GlSurvey.hpp"
#include "phongdiff/renderers/RendererFactory.hpp"

namespace phongdiff::app {

CLI::App& InfoCommand::addTo(CLI::App& cli) {
  CLI::App& cmd = *cli.add_subcommand(
      "info", "the GL platforms and devices here, and whether each runs the GL reference");
  cmd.add_flag("--json", args_.json, "print the same as JSON");
  cmd.add_option("--backend", args_.backend, "the driver of Mesa's software devices")
      ->capture_default_str();
  memory_.addTo(cmd);
  return cmd;
}

int InfoCommand::run() {
  memory_.apply();
  if (!renderers::isGlBackend(args_.backend))
    throw core::InputError("--backend: expected llvmpipe or softpipe, got '" +
                           shortText(args_.backend) + "'");
  return runInfo(args_);
}

namespace {

namespace gl = gl_reference;
using nlohmann::json;

json orNull(const std::string& s) {
  return s.empty() ? json() : json(s);
}

json deviceJson(const gl::GlDeviceSurvey& d) {
  return {{"device", gl::deviceName(d.device)}, {"detail", d.detail},
          {"gl_vendor", orNull(d.vendor)},      {"gl_renderer", orNull(d.renderer)},
          {"gl_version", orNull(d.version)},    {"runs_reference", d.runsReference},
          {"problem", orNull(d.problem)}};
}

json surveyJson(const std::vector<gl::GlPlatformSurvey>& all, const std::string& backend) {
  json platforms = json::array();
  for (const gl::GlPlatformSurvey& p : all) {
    json devices = json::array();
    for (const gl::GlDeviceSurvey& d : p.devices) devices.push_back(deviceJson(d));
    platforms.push_back({{"platform", gl::platformName(p.platform)},
                         {"built_in", p.builtIn},
                         {"library", orNull(p.library)},
                         {"problem", orNull(p.problem)},
                         {"client_extensions", orNull(p.extensions)},
                         {"devices", devices}});
  }
  return {{"phongdiff_version", PHONGDIFF_VERSION},
          {"default_platform", gl::platformName(gl::resolveGlOptions({}).platform)},
          {"backend", backend},
          {"platforms", platforms}};
}

void printSurvey(const std::vector<gl::GlPlatformSurvey>& all) {
  std::printf("phongdiff %s; the GL reference runs on %s by default\n", PHONGDIFF_VERSION,
              gl::platformName(gl::resolveGlOptions({}).platform).c_str());
  for (const gl::GlPlatformSurvey& p : all) {
    std::printf("\n%s%s%s\n", gl::platformName(p.platform).c_str(),
                p.library.empty() ? "" : (" (" + p.library + ")").c_str(),
                p.problem.empty() ? "" : (": " + core::oneLine(p.problem)).c_str());
    for (const gl::GlDeviceSurvey& d : p.devices) {
      const std::string name =
          p.platform == gl::GlPlatform::Osmesa ? "software" : gl::deviceName(d.device);
      std::printf("  %-12s %s\n", name.c_str(), d.detail.c_str());
      if (!d.renderer.empty())
        std::printf("  %-12s %s | %s | %s\n", "", d.vendor.c_str(), d.renderer.c_str(),
                    d.version.c_str());
      std::printf("  %-12s %s\n", "",
                  d.runsReference
                      ? "runs the GL reference (OpenGL 3.3 core)"
                      : ("cannot run the GL reference: " + core::oneLine(d.problem)).c_str());
    }
  }
}

}  // namespace

int runInfo(const InfoArgs& args) {
  const auto backend =
      args.backend == "softpipe" ? gl::GlBackend::Softpipe : gl::GlBackend::Llvmpipe;
  const std::vector<gl::GlPlatformSurvey> all = gl::surveyGl(backend);
  if (args.json)
    std::printf("%s\n", surveyJson(all, args.backend).dump(2).c_str());
  else
    printSurvey(all);
  return core::kExitOk;
}

}  // namespace phongdiff::app
