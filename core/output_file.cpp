#include "core/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/errors.hpp"

namespace vgas {
namespace fs = std::filesystem;
namespace {

std::string reason(int err) { return std::strerror(err); }

// Empty when `path` may be replaced by a regular file; otherwise why not.
std::string unreplaceable(const std::string& path) {
  struct stat st;
  // ENOTDIR: a part of the folder is a file; check_output_path reports it as a folder problem.
  if (::lstat(path.c_str(), &st) != 0) return errno == ENOENT || errno == ENOTDIR ? "" : "cannot be examined (" + reason(errno) + ")";
  if (S_ISLNK(st.st_mode)) return "is a symbolic link; allowed: a regular file or a new path (give the link's target)";
  if (S_ISDIR(st.st_mode)) return "is a directory; allowed: a regular file or a new path";
  if (!S_ISREG(st.st_mode)) return "is not a regular file (a device, FIFO or socket); allowed: a regular file or a new path";
  return "";
}

fs::path folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

// A new, empty file beside `path`, named "<name>.tmp.<pid>.<count>": unique per process and per
// call, so two writers (threads or processes) never share a temporary. Created with mode 0666 so
// that the umask applies as to any new file. Returns the name, or "" with errno set.
std::string create_temporary(const std::string& path) {
  static std::atomic<unsigned> counter{0};
  const fs::path p(path);
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string name = (folder_of(path) / (p.filename().string() + ".tmp." + std::to_string(::getpid()) + "." +
                                                 std::to_string(counter++))).string();
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return name;
    }
    if (errno != EEXIST) return "";
  }
  errno = EEXIST;
  return "";
}

// fsync of a file or folder by name; 0 or errno.
int sync_path(const std::string& path, bool directory) {
  const int fd = ::open(path.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY) | O_CLOEXEC);
  if (fd < 0) return errno;
  const int rc = ::fsync(fd);
  const int err = rc == 0 ? 0 : errno;
  if (::close(fd) != 0 && err == 0) return errno;
  return err;
}

}  // namespace

void check_output_path(const std::string& path, const std::string& option) {
  if (path.empty()) throw InputError(path, option, "is empty; allowed: a file path");
  if (const std::string why = unreplaceable(path); !why.empty()) throw InputError(path, option, why);
  std::error_code ec;
  fs::create_directories(folder_of(path), ec);
  if (ec) throw InputError(path, option, "its folder cannot be created (" + ec.message() + ")");
  const std::string probe = create_temporary(path);
  if (probe.empty()) throw InputError(path, option, "cannot be written: no file can be created in its folder (" + reason(errno) + ")");
  ::unlink(probe.c_str());
}

bool same_output_path(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(fs::absolute(a), ec) == fs::weakly_canonical(fs::absolute(b), ec);
}

AtomicOutput::AtomicOutput(std::string path) : path_(std::move(path)) {
  if (const std::string why = unreplaceable(path_); !why.empty()) throw RuntimeFailure("cannot write " + path_ + ": it " + why);
  std::error_code ec;
  fs::create_directories(folder_of(path_), ec);
  temp_ = create_temporary(path_);
  if (temp_.empty()) throw RuntimeFailure("cannot write " + path_ + ": cannot create a temporary file beside it (" + reason(errno) + ")");
}

AtomicOutput::~AtomicOutput() {
  if (!committed_) ::unlink(temp_.c_str());
}

void AtomicOutput::write(const std::string& bytes) {
  const std::string failed = "cannot write " + path_ + ": writing the temporary " + temp_ + " failed (";
  const std::string kept = "); the previous file (if any) is untouched";
  const int fd = ::open(temp_.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw RuntimeFailure(failed + reason(errno) + kept);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : EIO;
      ::close(fd);
      throw RuntimeFailure(failed + reason(err) + kept);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw RuntimeFailure(failed + reason(errno) + kept);
}

void AtomicOutput::commit() {
  const std::string failed = "cannot write " + path_ + ": ";
  const std::string kept = "; the previous file (if any) is untouched";
  if (const int err = sync_path(temp_, false)) throw RuntimeFailure(failed + "fsync: " + reason(err) + kept);
  // Checked again just before the rename: the target may have been replaced by a link meanwhile.
  if (const std::string why = unreplaceable(path_); !why.empty()) throw RuntimeFailure(failed + "it " + why + kept);
  if (::rename(temp_.c_str(), path_.c_str()) != 0) throw RuntimeFailure(failed + "rename: " + reason(errno) + kept);
  committed_ = true;
  // The file is complete under its name; a failed folder sync only risks the rename on a power cut.
  sync_path(folder_of(path_).string(), true);
}

}  // namespace vgas
