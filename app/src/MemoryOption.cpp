#include "MemoryOption.hpp"

#include "OptionParsing.hpp"
#include "phongdiff/core/InputError.hpp"
#include "phongdiff/core/MemoryBudget.hpp"

namespace phongdiff::app {

void MemoryOption::addTo(CLI::App& cmd) {
  option_ = cmd.add_option(
      "--max-memory", words_,
      "refuse (exit 2) a run that needs more memory than this, e.g. 2G (default: a quarter of "
      "physical memory)");
}

void MemoryOption::apply() const {
  core::MemoryBudget::setLimitOption("--max-memory");  // named when a run is refused
  if (option_->count() == 0) return;
  const std::uint64_t bytes = core::parseBytes(words_);
  if (bytes == 0)
    throw core::InputError("--max-memory: expected a size such as 512M, 4G or 1.5GiB, got '" +
                           shortText(words_) + "'");
  core::MemoryBudget::setLimit(bytes);
}

}  // namespace phongdiff::app
