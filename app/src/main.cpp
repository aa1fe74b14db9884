// phongdiff: the command line (docs/cli.md). Registers every command (one file each:
// its options and its handler), parses, runs the one chosen, and maps failures onto exit
// codes (ExitCode.hpp).
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "AccuracyCommand.hpp"
#include "BenchCommand.hpp"
#include "CheckCommand.hpp"
#include "CompareCommand.hpp"
#include "DiagnoseCommand.hpp"
#include "ExitCode.hpp"
#include "ExplainCommand.hpp"
#include "InfoCommand.hpp"
#include "OptionParsing.hpp"
#include "RegressCommand.hpp"
#include "RenderCommand.hpp"
#include "phongdiff/core/CleanupOnSignal.hpp"

namespace {

using namespace phongdiff;

// In the order --help lists them.
std::vector<std::unique_ptr<app::Command>> allCommands(const std::string& program) {
  std::vector<std::unique_ptr<app::Command>> all;
  all.push_back(std::make_unique<app::RenderCommand>());
  all.push_back(std::make_unique<app::CompareCommand>());
  all.push_back(std::make_unique<app::CheckCommand>());
  all.push_back(std::make_unique<app::AccuracyCommand>());
  all.push_back(std::make_unique<app::RegressCommand>(program));
  all.push_back(std::make_unique<app::DiagnoseCommand>());
  all.push_back(std::make_unique<app::ExplainCommand>());
  all.push_back(std::make_unique<app::BenchCommand>());
  all.push_back(std::make_unique<app::InfoCommand>());
  return all;
}

// CLI11 says "A subcommand is required" for a mistyped command; say what was wrong.
bool knownCommand(int argc, char** argv, const std::vector<std::string>& names) {
  if (argc < 2) {
    std::fprintf(stderr, "phongdiff: expected a command: %s (see phongdiff --help)\n",
                 app::wordList(names).c_str());
    return false;
  }
  const std::string first = argv[1];
  if (!first.empty() && first[0] == '-') return true;  // --help, or CLI11's own error
  for (const std::string& name : names)
    if (first == name) return true;
  std::fprintf(stderr, "phongdiff: unknown command '%s' (expected %s; see phongdiff --help)\n",
               core::oneLine(app::shortText(first)).c_str(), app::wordList(names).c_str());
  return false;
}

int run(int argc, char** argv) {
  CLI::App cli{
      "phongdiff: render a scene with a software Phong rasterizer and with GLSL on OpenGL, "
      "and compare the two pixel by pixel"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", std::string("phongdiff ") + PHONGDIFF_VERSION,
                       "print the version and exit");
  const auto commands = allCommands(argc > 0 ? argv[0] : "phongdiff");
  std::vector<CLI::App*> subcommands;
  std::vector<std::string> names;
  for (const auto& command : commands) {
    subcommands.push_back(&command->addTo(cli));
    names.push_back(subcommands.back()->get_name());
  }

  if (!knownCommand(argc, argv, names)) return core::kExitBadInput;
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "phongdiff: %s (see phongdiff --help)\n", core::oneLine(e.what()).c_str());
    return core::kExitBadInput;
  }
  for (std::size_t i = 0; i < commands.size(); ++i)
    if (*subcommands[i]) return commands[i]->run();
  throw std::logic_error("the parse chose no command");  // require_subcommand(1) forbids it
}

}  // namespace

int main(int argc, char** argv) {
  // First, before any thread exists: an interrupted run removes its temporary outputs.
  core::CleanupOnSignal::install();
  try {
    return run(argc, argv);
  } catch (...) {
    return app::reportCurrentException();
  }
}
