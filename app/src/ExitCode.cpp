#include "ExitCode.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>

#include "phongdiff/gl_reference/GlError.hpp"
#include "phongdiff/scene/InputError.hpp"

namespace phongdiff::app {

namespace {

int say(int code, const std::string& text) {
  std::fprintf(stderr, "phongdiff: %s\n", oneLine(text).c_str());
  return code;
}

}  // namespace

std::string oneLine(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

int reportCurrentException() {
  try {
    throw;
  } catch (const scene::InputError& e) {
    return say(kExitBadInput, e.what());
  } catch (const gl_reference::GlError& e) {
    return say(kExitRendererUnavailable, std::string("GL reference unavailable: ") + e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    // Raised on a path the user gave (an output name too long, a loop of links).
    const std::string path = e.path1().empty() ? std::string("path") : e.path1().string();
    return say(kExitBadInput, path + ": " + e.code().message());
  } catch (const std::bad_alloc&) {
    // Input-sized allocations are checked against --max-memory first, so this is ours.
    return say(kExitInternalError,
               "internal error: out of memory outside the checked budget (please report it)");
  } catch (const std::exception& e) {
    return say(kExitInternalError, std::string("internal error: ") + e.what());
  } catch (...) {
    return say(kExitInternalError, "internal error: unknown exception");
  }
}

}  // namespace phongdiff::app
