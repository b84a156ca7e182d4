#include "compare/scan_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>

#include "core/scene/errors.hpp"

namespace vgas::compare {
namespace {

std::string holder_of(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "another process" : "process " + pid;
}

}  // namespace

ScanLock::ScanLock(const std::string& scan_path) : lock_path_(scan_path + ".lock") {
  // The lock is the first thing a scan puts in its folder.
  std::error_code ignored;  // a folder that cannot be made shows up as the open's error below
  const std::filesystem::path folder = std::filesystem::path(scan_path).parent_path();
  if (!folder.empty()) std::filesystem::create_directories(folder, ignored);
  // The holder removes the lock file when it finishes; a process that opened the file just before
  // that would lock a removed inode. So after taking the lock, check that the name still leads to
  // the locked inode, and start again if not.
  for (int attempt = 0; attempt < 100; ++attempt) {
    // No symbolic link is followed (issue 29: `ln -s victim s.h5.lock` made a scan write its pid
    // into the victim and unlink the link): a new lock file is created with O_EXCL, an existing
    // one opened with O_NOFOLLOW, and anything but a regular file is refused.
    int fd = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0 && errno == EEXIST) {
      fd = ::open(lock_path_.c_str(), O_RDWR | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
      if (fd < 0 && errno == ENOENT) continue;  // removed by its holder between the two opens
    }
    struct stat own;
    if (fd < 0 && errno == ELOOP)
      throw InputError(scan_path, "--out", "its lock file " + lock_path_ + " is a symbolic link, which vgas never follows; "
                                           "allowed: remove the link (a lock file is a plain file vgas makes itself)");
    if (fd < 0)
      throw InputError(scan_path, "--out", "cannot create the lock file " + lock_path_ + " (" + std::strerror(errno) + ")");
    if (::fstat(fd, &own) != 0 || !S_ISREG(own.st_mode)) {
      ::close(fd);
      throw InputError(scan_path, "--out", "its lock file " + lock_path_ + " is not a regular file; allowed: remove it");
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      const std::string holder = holder_of(fd);
      ::close(fd);
      if (err == EWOULDBLOCK)
        throw InputError(scan_path, "--out", "is being written by another vgas scan (" + holder + ", lock " + lock_path_ +
                                                 "); allowed: wait until it ends (then rerun to resume) or another --out path");
      throw InputError(scan_path, "--out", "cannot lock " + lock_path_ + " (" + std::strerror(err) + ")");
    }
    struct stat by_name;
    if (::lstat(lock_path_.c_str(), &by_name) == 0 && own.st_ino == by_name.st_ino && own.st_dev == by_name.st_dev) {
      const std::string pid = std::to_string(::getpid()) + "\n";
      // The pid only improves a refused scan's message; the lock holds without it.
      if (::ftruncate(fd, 0) == 0) (void)!::pwrite(fd, pid.data(), pid.size(), 0);
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  throw InputError(scan_path, "--out", "could not take the lock " + lock_path_ + " (it keeps being replaced)");
}

ScanLock::~ScanLock() {
  if (fd_ < 0) return;
  // While still holding the lock (see the constructor), and only the lock file this scan holds:
  // not whatever was put under its name meanwhile.
  struct stat own, by_name;
  if (::fstat(fd_, &own) == 0 && ::lstat(lock_path_.c_str(), &by_name) == 0 && own.st_ino == by_name.st_ino &&
      own.st_dev == by_name.st_dev)
    ::unlink(lock_path_.c_str());
  ::close(fd_);
}

}  // namespace vgas::compare
