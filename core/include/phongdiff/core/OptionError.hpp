#pragma once
// Bad input in an option of a call rather than in a file: `option` names the parameter
// as the library knows it ("shard", "case", "out", "threads"), the message says what was
// expected and never names a command-line flag. The front end that took the value from
// its user says which of its own options that is (Failure::option): the command line
// prefixes "--shard: " (app/src/ExitCode.cpp), a Python binding would name its keyword.
// Exit code 2, as every InputError.
#include <string>
#include <utility>

#include "phongdiff/core/InputError.hpp"

namespace phongdiff::core {

class OptionError : public InputError {
 public:
  OptionError(std::string option, const std::string& what)
      : InputError(what), option_(std::move(option)) {}
  const std::string& option() const { return option_; }

 private:
  std::string option_;
};

}  // namespace phongdiff::core
