// Inputs found by the fuzzers (fuzz/, `make fuzz`), each of which broke the loader's contract:
// any scene text or --set override either loads or is refused with an InputError naming the file
// (or the flag) and the key.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "core/io/scene_io.hpp"
#include "core/scene/errors.hpp"

using namespace vgas;
using Catch::Matchers::Contains;

namespace {
// The InputError a load is refused with; FAIL when it loads or throws something else.
template <class Load>
InputError refusal(Load&& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e;
  } catch (const std::exception& e) {
    FAIL("not an InputError: " << e.what());
  }
  FAIL("loaded");
  throw;  // unreachable
}
}  // namespace

TEST_CASE("fuzz: a --set value that is neither TOML nor a plain word is an InputError naming --set", "[scene][unit]") {
  // fuzz_set_override: invalid UTF-8 in the value escaped as toml::parse_error.
  for (const std::string& value : {std::string("\xc8" "0.05"), std::string("a\"b"), std::string("a\\q")}) {
    INFO(value);
    const InputError e = refusal([&] { return default_scene({"box.height=" + value}); });
    CHECK(e.file() == "--set");
    CHECK(e.key() == "box.height");
    CHECK_THAT(e.what(), Contains("neither TOML nor a plain word"));
  }
}
