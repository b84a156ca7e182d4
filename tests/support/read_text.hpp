#pragma once
// A whole text file as a string (empty when it cannot be read), for tests that check what a
// command wrote.
#include <fstream>
#include <sstream>
#include <string>

namespace vgas_test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace vgas_test
