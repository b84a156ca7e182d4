// libFuzzer target: the `--set KEY=VALUE` overrides (core/io/scene_io.hpp, parse_scene's overrides)
// applied to the default scene. The input is split at newlines, one override per line, so that
// sequences (a section replaced, then one of its keys set) are explored too.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz/fuzz_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> overrides(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') overrides.emplace_back();
    else overrides.back() += static_cast<char>(data[i]);
  }
  vgas::fuzz::check_contract([&] {
    return vgas::parse_scene(vgas::default_scene_text(), "default.toml", overrides, vgas::compare::scene_sections());
  });
  return 0;
}
