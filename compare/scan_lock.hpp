#pragma once
// One scan file, one writer (issue 14): two scans writing the same file at once each rewrote it
// from their own points, so both reported success while half of the points were missing. A
// ScanLock is an exclusive flock(2) on "<scan file>.lock" beside it (not on the scan file itself:
// every store replaces the scan file by a rename, and a lock on the old inode would protect
// nothing). The lock dies with the process, so a killed scan never leaves a stale lock behind.
#include <string>

namespace vgas::compare {

class ScanLock {
 public:
  // Takes the lock or throws InputError naming the scan file, the holder's pid and what to do.
  explicit ScanLock(const std::string& scan_path);
  ~ScanLock();  // removes the lock file and releases the lock
  ScanLock(const ScanLock&) = delete;
  ScanLock& operator=(const ScanLock&) = delete;
  const std::string& path() const { return lock_path_; }

 private:
  std::string lock_path_;
  int fd_ = -1;
};

}  // namespace vgas::compare
