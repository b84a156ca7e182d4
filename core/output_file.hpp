#pragma once
// Output files that can never be lost or half-written (docs/architecture.md, "Results and files", issue 14).
// The content goes to a fresh temporary file in the target's folder (a rename is atomic only
// within one file system), is synced to disk, and only then renamed over the target; any failure
// before the rename leaves the old file untouched and removes the temporary.
#include <string>

namespace vgas {

// Refuses, before a run starts, an output that could not be written or must not be replaced
// (InputError naming `path` and `option`, e.g. "--out"):
//  - an existing path that is not a regular file: a directory, a device node, a FIFO, a socket
//    (as root, `--out /dev/null` would otherwise replace /dev/null by a regular file);
//  - a symbolic link (the rename would replace the link itself, not the file it points to);
//  - a folder that cannot be created or in which no file can be created (probed by creating and
//    removing a temporary file: permission bits say nothing about a read-only mount, or to root).
void check_output_path(const std::string& path, const std::string& option);

// Whether two output paths name the same file (also through "./", "..", or an existing hard link).
bool same_output_path(const std::string& a, const std::string& b);

// One output in the making. The constructor checks the target (as check_output_path, but a
// refusal is a RuntimeFailure: by then the run is done) and creates the temporary; write to
// temp_path(), then commit(). Destroyed without a successful commit(), it removes the temporary.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::string path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& temp_path() const { return temp_; }
  // Writes `bytes` as the whole content of the temporary, every write and the close checked
  // (RuntimeFailure with the reason, e.g. "File too large" or "No space left on device").
  void write(const std::string& bytes);
  // fsync the temporary, rename it over the target, fsync the folder (so the rename survives a
  // power cut). Throws RuntimeFailure naming the target and the reason.
  void commit();

 private:
  std::string path_, temp_;
  bool committed_ = false;
};

}  // namespace vgas
