#pragma once
// One subcommand of phongdiff (docs/cli.md): its options and its handler, in one file
// per command. main.cpp registers every command, parses, and runs the one chosen.
#include <CLI/CLI.hpp>

namespace phongdiff::app {

class Command {
 public:
  virtual ~Command() = default;
  // Adds the subcommand and its options to `cli` and returns it. The options are bound to
  // this object's members, so it must outlive the parse.
  virtual CLI::App& addTo(CLI::App& cli) = 0;
  // After the parse, when this command was chosen: turns its words into the handler's
  // arguments (core::InputError naming the option) and runs the handler. Returns the
  // exit code (ExitCode.hpp).
  virtual int run() = 0;
};

}  // namespace phongdiff::app
