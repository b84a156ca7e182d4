// libFuzzer target: scene TOML text -> Scene (core/io/scene_io.hpp, parse_scene). Seeds: the shipped
// scenes (make fuzz copies data/scenes/**/*.toml into the build folder).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz/fuzz_contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  vgas::fuzz::check_contract([&] { return vgas::parse_scene(text, "fuzz.toml", {}, vgas::compare::scene_sections()); });
  return 0;
}
