// core/'s contract (docs/architecture.md, "core/"): five folders by kind, each including only its
// own and the folders below it, model < stats < scene < run < io; no source file outside them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::vector<std::string> layers{"model", "stats", "scene", "run", "io"};

int layer_of(const std::string& folder) {
  auto it = std::find(layers.begin(), layers.end(), folder);
  return it == layers.end() ? -1 : static_cast<int>(it - layers.begin());
}

bool is_source(const fs::path& p) {
  const std::string name = p.filename().string();
  return p.extension() == ".hpp" || p.extension() == ".cpp" || name.ends_with(".hpp.in");
}

// The core folders a file includes ("core/<folder>/<name>.hpp"), with the included file's name.
std::vector<std::pair<std::string, std::string>> core_includes(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  static const std::regex include(R"re(#include\s+"core/([a-z_]+)/([a-z_0-9.]+)")re");
  std::vector<std::pair<std::string, std::string>> out;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), include); it != std::sregex_iterator(); ++it)
    out.emplace_back((*it)[1].str(), (*it)[2].str());
  return out;
}

}  // namespace

TEST_CASE("core/: every source file sits in one of the five folders") {
  const fs::path core = fs::path(VGAS_SOURCE_DIR) / "core";
  int files = 0;
  for (auto& entry : fs::directory_iterator(core)) {
    if (entry.is_regular_file()) {
      INFO(entry.path().string());
      CHECK_FALSE(is_source(entry.path()));
    } else if (entry.is_directory()) {
      INFO(entry.path().string());
      CHECK(layer_of(entry.path().filename().string()) >= 0);
      for (auto& f : fs::directory_iterator(entry.path()))
        if (is_source(f.path())) ++files;
    }
  }
  CHECK(files > 50);  // the walk found core's sources, not an empty or moved folder
}

TEST_CASE("core/: a folder includes only its own and the folders below it") {
  const fs::path core = fs::path(VGAS_SOURCE_DIR) / "core";
  int includes = 0;
  for (auto& folder : fs::directory_iterator(core)) {
    if (!folder.is_directory()) continue;
    const int own = layer_of(folder.path().filename().string());
    for (auto& f : fs::directory_iterator(folder.path())) {
      if (!is_source(f.path())) continue;
      for (auto& [to, name] : core_includes(f.path())) {
        ++includes;
        INFO(f.path().string() << " includes core/" << to << "/" << name);
        CHECK(layer_of(to) >= 0);
        CHECK(layer_of(to) <= own);
        // a generated header is configured from its .in beside it (core/CMakeLists.txt)
        CHECK((fs::exists(core / to / name) || fs::exists(core / to / (name + ".in"))));
      }
    }
  }
  CHECK(includes > 50);
}
