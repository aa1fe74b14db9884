#include "phongdiff/gl_reference/GlContextInfo.hpp"

namespace phongdiff::gl_reference {

std::vector<std::pair<std::string, std::string>> GlContextInfo::keys() const {
  std::vector<std::pair<std::string, std::string>> k = {{"gl_platform", platformName(platform)},
                                                        {"gl_device", device}};
  if (!deviceDetail.empty()) k.emplace_back("gl_device_detail", deviceDetail);
  if (backend) k.emplace_back("gl_backend", backendName(*backend));
  k.insert(k.end(), {{"gl_vendor", vendor}, {"gl_renderer", renderer}, {"gl_version", version}});
  return k;
}

std::string GlContextInfo::placeText() const {
  if (platform == GlPlatform::Osmesa) return "OSMesa";
  if (device == "software") return "EGL, software device";
  if (device == "surfaceless") return "EGL, surfaceless platform";
  return "EGL, device " + device + (deviceDetail.empty() ? "" : " (" + deviceDetail + ")");
}

}  // namespace phongdiff::gl_reference
