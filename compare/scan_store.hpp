#pragma once
// The scan file: every finished point, stored as soon as it completes (the whole file rewritten
// atomically), so an interrupted scan loses nothing and a rerun skips the finished points.
// Layout: docs/hdf5-layout.md ("Scan files"). One store per file at a time: the store holds an
// exclusive lock beside the file for its lifetime (compare/scan_lock.hpp).
#include <map>
#include <mutex>
#include <string>

#include "compare/exponents.hpp"
#include "compare/scan_lock.hpp"
#include "core/result.hpp"

namespace vgas::compare {

class ScanStore {
 public:
  // Locks `path` (InputError if another store holds it) and opens it if it exists: it must be a
  // scan of the same base scene, with the same --set values in any order (InputError otherwise).
  ScanStore(std::string path, const Scene& base);

  bool has(const std::string& key) const;
  void add(const std::string& key, Result result);  // thread-safe; rewrites the file
  void set_fits(std::vector<ExponentFit> fits);      // rewrites the file
  std::map<std::string, Result> results() const;
  const std::string& path() const { return path_; }
  int loaded_points() const { return loaded_; }

 private:
  void write_locked() const;
  std::string path_;
  ScanLock lock_;  // taken before the file is read, held until the store is gone
  Scene base_;
  std::map<std::string, Result> results_;
  std::vector<ExponentFit> fits_;
  int loaded_ = 0;
  mutable std::mutex mutex_;
};

// Reads the points of a scan file (for plotting and reports).
std::map<std::string, Result> read_scan_points(const std::string& path);

// The --set values as one text independent of their order: one "key=value" line per key, the last
// value given for a key kept (as parse_scene applies them), sorted by key, spaces trimmed.
std::string canonical_overrides(const std::vector<std::string>& overrides);

}  // namespace vgas::compare
