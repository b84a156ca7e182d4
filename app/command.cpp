#include "app/command.hpp"

#include <fmt/core.h>

#include "compare/levels.hpp"

namespace vgas::cli {

int dry_run_done(const std::string& command) {
  fmt::print("dry run: the {} command line, its scene and its outputs are valid; nothing was run or written\n", command);
  return 0;
}

std::string joined_level_names(const std::string& separator, const std::string& last_separator) {
  const auto names = compare::level_names();
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? last_separator : separator) + names[i];
  return out;
}

}  // namespace vgas::cli
