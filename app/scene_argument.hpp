#pragma once
// The scene a subcommand reads: its positional `scene` (a TOML file) and its `--set KEY=VALUE`
// overrides, registered on the subcommand the same way by every command that takes a scene.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "core/scene/scene.hpp"

namespace vgas::cli {

struct SceneArgument {
  std::string path;  // empty: the embedded default scene
  std::vector<std::string> overrides;

  // `required`: a scene file must be given (scan); otherwise the embedded default scene is used.
  void add_to(CLI::App& command, bool required);
  // Every scene is read with the registered levels' sections ([particles], [dsmc], [hydro]).
  Scene load() const;
};

}  // namespace vgas::cli
