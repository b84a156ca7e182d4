#include "core/scene/errors.hpp"

#include <fmt/core.h>

namespace vgas {

static std::string compose(const std::string& file, const std::string& key, const std::string& problem, int line) {
  const std::string where = file.empty() ? "<input>" : file;
  const std::string at = line > 0 ? fmt::format("{}:{}", where, line) : where;
  return key.empty() ? fmt::format("{}: {}", at, problem) : fmt::format("{}: {}: {}", at, key, problem);
}

InputError::InputError(std::string file, std::string key, std::string problem, int line)
    : std::runtime_error(compose(file, key, problem, line)),
      file_(std::move(file)),
      key_(std::move(key)),
      problem_(std::move(problem)),
      line_(line) {}

}  // namespace vgas
