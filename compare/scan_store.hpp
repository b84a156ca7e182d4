#pragma once
// The scan file: every finished point, stored as soon as it completes (the whole file rewritten
// atomically), so an interrupted scan loses nothing and a rerun skips the finished points.
// Layout: docs/hdf5-layout.md ("Scan files").
#include <map>
#include <mutex>
#include <string>

#include "compare/exponents.hpp"
#include "core/result.hpp"

namespace vgas::compare {

class ScanStore {
 public:
  // Opens `path` if it exists (it must be a scan of the same base scene: InputError otherwise).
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
  Scene base_;
  std::map<std::string, Result> results_;
  std::vector<ExponentFit> fits_;
  int loaded_ = 0;
  mutable std::mutex mutex_;
};

// Reads the points of a scan file (for plotting and reports).
std::map<std::string, Result> read_scan_points(const std::string& path);

}  // namespace vgas::compare
