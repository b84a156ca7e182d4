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
#include "core/run/result.hpp"

namespace vgas::compare {

class ScanStore {
 public:
  // Locks `path` (InputError if another store holds it) and opens it if it exists: it must be a
  // scan of the same base scene, with the same --set values in any order, and the same
  // `point_settings`: the text of every other setting that changes a point (--theta-error,
  // --theta-of, a paper resolution; issue 29: points of three precision targets were resumed into
  // one file and fitted together). InputError otherwise. A point whose data fail their checksum
  // is dropped, said on stderr, and computed again.
  ScanStore(std::string path, const Scene& base, std::string point_settings = "", bool keep_incomplete = false);

  // Whether the point is stored and done: complete, or incomplete with keep_incomplete (an
  // incomplete point is computed again on resume, issue 29).
  bool has(const std::string& key) const;
  int incomplete_stored() const;  // incomplete points loaded from the file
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
  std::string point_settings_;
  bool keep_incomplete_ = false;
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
