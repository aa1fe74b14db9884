#include "phongdiff/core/Failure.hpp"

#include <exception>
#include <filesystem>
#include <new>

#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/OptionError.hpp"
#include "phongdiff/core/RendererUnavailable.hpp"

namespace phongdiff::core {

int Failure::exitCode() const {
  switch (kind) {
    case FailureKind::BadInput:
      return kExitBadInput;
    case FailureKind::RendererUnavailable:
      return kExitRendererUnavailable;
    case FailureKind::Internal:
      break;
  }
  return kExitInternalError;
}

Failure currentFailure() {
  try {
    throw;
  } catch (const OptionError& e) {
    return {FailureKind::BadInput, oneLine(e.what()), e.option()};
  } catch (const InputError& e) {
    return {FailureKind::BadInput, oneLine(e.what())};
  } catch (const RendererUnavailable& e) {
    return {FailureKind::RendererUnavailable, oneLine(e.what())};
  } catch (const std::filesystem::filesystem_error& e) {
    // Raised on a path the user gave (an output name too long, a loop of links).
    const std::string path = e.path1().empty() ? std::string("path") : e.path1().string();
    return {FailureKind::BadInput, oneLine(path + ": " + e.code().message())};
  } catch (const std::bad_alloc&) {
    // Input-sized allocations are checked against the memory budget first, so this is ours.
    return {FailureKind::Internal,
            "internal error: out of memory outside the checked budget (please report it)"};
  } catch (const std::exception& e) {
    return {FailureKind::Internal, oneLine(std::string("internal error: ") + e.what())};
  } catch (...) {
    return {FailureKind::Internal, "internal error: unknown exception"};
  }
}

std::string oneLine(std::string text) {
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace phongdiff::core
