#pragma once
// The two kinds of failure vgas reports (docs/architecture.md, "Errors"):
//  - InputError: bad input; names the file, the key and the allowed range; the CLI exits 2.
//  - RuntimeFailure: a run that could not finish (no convergence, a broken invariant); exit 1.
#include <stdexcept>
#include <string>

namespace vgas {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key, std::string problem, int line = 0);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }
  const std::string& problem() const { return problem_; }  // the message without file and key

 private:
  std::string file_, key_, problem_;
  int line_;
};

class RuntimeFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A part of vgas that is not written yet: says so, exit 1.
class NotBuilt : public RuntimeFailure {
 public:
  explicit NotBuilt(const std::string& what) : RuntimeFailure(what + " is not built yet") {}
};

}  // namespace vgas
