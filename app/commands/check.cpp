// `vgas check [SCENE]`: a scene's derived quantities and effects, each level's memory estimate, or
// the scene's error.
#include <fmt/core.h>

#include <optional>

#include "app/command.hpp"
#include "app/scene_argument.hpp"
#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "core/run/memory_estimate.hpp"
#include "core/scene/errors.hpp"

namespace vgas::cli {
namespace {

// Each level's memory estimate, then the first refusal: `vgas check` refuses what `vgas run` would
// refuse at some level, the same way (a level's solve applies its refusal before allocating).
void print_memory_estimates(const Scene& scene) {
  std::optional<InputError> refused;
  for (const auto& level : compare::registered_levels()) {
    const MemoryEstimate m = level.estimate_memory(scene);
    fmt::print("  {:<26} about {} (largest: {}, {})\n", "memory, " + level.name + " level", format_bytes(m.bytes()),
               m.largest().what, format_bytes(m.largest().bytes));
    try {
      level.refuse_if_too_large(scene, physical_memory_bytes());
    } catch (const InputError& e) {
      if (!refused) refused = e;
    }
  }
  if (refused) throw *refused;
}

class CheckCommand : public Command {
 public:
  explicit CheckCommand(CLI::App& vgas) : Command(vgas, "check", "print a scene's derived quantities and effects, or its error") {
    scene_.add_to(app(), false);
  }

  int execute(const compare::CommonOptions&) override {
    const Scene scene = scene_.load();
    fmt::print("{}", describe_scene(scene, compare::scene_sections()));
    print_memory_estimates(scene);
    // A law a level is not compiled for is refused here, naming the key, not inside a run.
    for (const auto& level : compare::registered_levels())
      if (level.refuse_unusable_laws) level.refuse_unusable_laws(scene);
    return 0;
  }

 private:
  SceneArgument scene_;
};

}  // namespace

std::unique_ptr<Command> make_check_command(CLI::App& vgas) { return std::make_unique<CheckCommand>(vgas); }

}  // namespace vgas::cli
