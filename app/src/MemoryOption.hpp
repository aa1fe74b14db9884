#pragma once
// --max-memory, which every command has (docs/cli.md): the limit of
// core::MemoryBudget, checked before a run allocates by its input's size.
#include <string>

#include <CLI/CLI.hpp>

namespace phongdiff::app {

class MemoryOption {
 public:
  void addTo(CLI::App& cmd);
  // After the parse: sets the budget's limit when the option was given; throws
  // core::InputError naming the option for a word that is not a size.
  void apply() const;

 private:
  std::string words_;
  CLI::Option* option_ = nullptr;
};

}  // namespace phongdiff::app
