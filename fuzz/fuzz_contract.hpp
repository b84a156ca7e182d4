#pragma once
// The contract both fuzzers check (issue 14): any input either loads or is refused with vgas's
// InputError (docs/errors.md). Another exception type is a bug: it reaches the CLI as an
// unexplained failure (exit 1) instead of naming the file, the key and the allowed range. Crashes,
// hangs and sanitizer reports are caught by libFuzzer itself.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "compare/levels.hpp"
#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"
#include "core/scene/scene.hpp"

namespace vgas::fuzz {

// Loads with `load`; on success does what `vgas check` does with a scene (describe it, write its
// JSON), so that derived quantities of extreme but accepted values are exercised too.
template <class Load>
void check_contract(Load&& load) {
  try {
    const Scene scene = load();
    (void)describe_scene(scene, compare::scene_sections());
    (void)scene_to_json(scene).dump();
  } catch (const InputError&) {
    // the documented refusal
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz contract broken: %s escaped instead of an InputError\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz contract broken: a non-std exception escaped\n");
    std::abort();
  }
}

}  // namespace vgas::fuzz
