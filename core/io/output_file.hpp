#pragma once
// Output files that can never be lost or half-written (docs/architecture.md, "Results and files", issue 14).
// The content goes to a fresh temporary file in the target's folder (a rename is atomic only
// within one file system), is synced to disk, and only then renamed over the target; any failure
// before the rename leaves the old file untouched and removes the temporary.
#include <string>
#include <vector>

namespace vgas {

// The file formats vgas writes, as told by a file's first bytes (issue 29: `run --json scan.h5`
// replaced a 12-point scan by a JSON summary, `plot r.h5 --xyz r.h5` its own input).
enum class OutputFormat { any, hdf5, json, csv, xyz, png, svg, gif, text, other };
const char* format_name(OutputFormat f);  // "HDF5", "JSON", "CSV", ...
// The format of an existing, non-empty file; `any` when there is none or it is empty.
OutputFormat existing_format(const std::string& path);

// Refuses, before a run starts, an output that could not be written or must not be replaced
// (InputError naming `path` and `option`, e.g. "--out"):
//  - an empty path, or one that ends in '/' (a folder, not a file);
//  - an existing file of another format than `format` (unless `format` is `any`);
//  - an existing file that is read-only (no write bit, or not writable by this user): it stays
//    as its owner left it, never replaced behind its back by a writable copy;
//  - an existing path that is not a regular file: a directory, a device node, a FIFO, a socket
//    (as root, `--out /dev/null` would otherwise replace /dev/null by a regular file);
//  - a symbolic link (the rename would replace the link itself, not the file it points to);
//  - a folder that cannot be created or in which no file can be created (probed by creating and
//    removing a temporary file: permission bits say nothing about a read-only mount, or to root).
// With `probe` false (`--dry-run`) nothing is created: no folder, no probe file; only what exists
// is examined.
void check_output_path(const std::string& path, const std::string& option, OutputFormat format = OutputFormat::any,
                       bool probe = true);

// One file a command is going to write, and which option or role names it ("--out", "the CSV
// summary of --out").
struct PlannedOutput {
  std::string path, role;
  OutputFormat format = OutputFormat::any;
  // A file the command reads, or one checked by its own writer (the scan lock): not checked here,
  // only kept apart from the outputs.
  bool is_input = false;
};
// check_output_path on each, then refuses two outputs of one command on the same file (issue 29:
// `scan --out x.csv` wrote its CSV summary over the scan just computed), naming both roles.
void check_planned_outputs(const std::vector<PlannedOutput>& outputs, bool probe = true);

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
