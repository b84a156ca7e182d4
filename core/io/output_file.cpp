#include "core/io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "core/scene/errors.hpp"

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
  // A rename replaces a read-only file as easily as any (the folder is what is written): the mode
  // is the owner's word that it stays (and root's access() allows all, so the bits are read too).
  if ((st.st_mode & 0222) == 0 || ::access(path.c_str(), W_OK) != 0)
    return fmt::format("is read-only (mode {:04o}); vgas does not replace it: allowed: make it writable (chmod u+w) or "
                       "another path",
                       st.st_mode & 07777);
  return "";
}

// The first bytes of a regular file (nothing else is opened: a device may act on an open).
std::string head_of(const std::string& path, std::size_t bytes) {
  struct stat st;
  if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return {};
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return {};
  std::string out(bytes, '\0');
  const ssize_t n = ::read(fd, out.data(), bytes);
  ::close(fd);
  out.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  return out;
}

bool is_identifier_list(const std::string& line) {
  if (line.find(',') == std::string::npos) return false;
  bool start = true;
  for (char c : line) {
    if (c == ',') {
      if (start) return false;
      start = true;
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_' ||
               (!start && (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-'))) {
      start = false;
    } else {
      return false;
    }
  }
  return !start;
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
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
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
  const int fd = ::open(path.c_str(), (directory ? O_RDONLY | O_DIRECTORY : O_RDONLY | O_NOFOLLOW) | O_CLOEXEC);
  if (fd < 0) return errno;
  const int rc = ::fsync(fd);
  const int err = rc == 0 ? 0 : errno;
  if (::close(fd) != 0 && err == 0) return errno;
  return err;
}

}  // namespace

const char* format_name(OutputFormat f) {
  switch (f) {
    case OutputFormat::any: return "any";
    case OutputFormat::hdf5: return "HDF5";
    case OutputFormat::json: return "JSON";
    case OutputFormat::csv: return "CSV";
    case OutputFormat::xyz: return "extended XYZ";
    case OutputFormat::png: return "PNG";
    case OutputFormat::svg: return "SVG";
    case OutputFormat::gif: return "GIF";
    case OutputFormat::text: return "text";
    case OutputFormat::other: return "binary";
  }
  return "?";
}

OutputFormat existing_format(const std::string& path) {
  const std::string head = head_of(path, 512);
  if (head.empty()) return OutputFormat::any;
  if (head.rfind("\x89HDF\r\n\x1a\n", 0) == 0) return OutputFormat::hdf5;
  if (head.rfind("\x89PNG", 0) == 0) return OutputFormat::png;
  if (head.rfind("GIF8", 0) == 0) return OutputFormat::gif;
  if (head.find('\0') != std::string::npos) return OutputFormat::other;
  if (head.find("<svg") != std::string::npos) return OutputFormat::svg;
  const std::size_t first = head.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && head[first] == '{') return OutputFormat::json;
  if (first != std::string::npos && head[first] == '[') {  // a JSON array, not a TOML [section]
    const std::size_t next = head.find_first_not_of(" \t\r\n", first + 1);
    const std::string rest = next == std::string::npos ? "" : head.substr(next);
    if (rest.empty() || std::string("{[\"]-0123456789").find(rest[0]) != std::string::npos || rest.rfind("true", 0) == 0 ||
        rest.rfind("false", 0) == 0 || rest.rfind("null", 0) == 0)
      return OutputFormat::json;
  }
  std::string line = head.substr(0, head.find('\n'));
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
  if (!line.empty() && line.find_first_not_of("0123456789 ") == std::string::npos) return OutputFormat::xyz;
  if (is_identifier_list(line)) return OutputFormat::csv;
  return OutputFormat::text;
}

void check_output_path(const std::string& path, const std::string& option, OutputFormat format, bool probe) {
  if (path.empty()) throw InputError(path, option, "is empty; allowed: a file path");
  if (path.find('\0') != std::string::npos) throw InputError(path, option, "holds a NUL character; allowed: a file path");
  if (path.back() == '/') throw InputError(path, option, "ends in '/' (a folder); allowed: a file path");
  if (const std::string why = unreplaceable(path); !why.empty()) throw InputError(path, option, why);
  if (const OutputFormat found = existing_format(path);
      format != OutputFormat::any && found != OutputFormat::any && found != format)
    throw InputError(path, option, fmt::format("exists and holds {} data, not {}; vgas replaces a file only by one of its own "
                                               "kind: allowed: a new path or a {} file",
                                               format_name(found), format_name(format), format_name(format)));
  if (!probe) return;
  std::error_code ec;
  fs::create_directories(folder_of(path), ec);
  if (ec) throw InputError(path, option, "its folder cannot be created (" + ec.message() + ")");
  const std::string probe_file = create_temporary(path);
  if (probe_file.empty()) throw InputError(path, option, "cannot be written: no file can be created in its folder (" + reason(errno) + ")");
  ::unlink(probe_file.c_str());
}

void check_planned_outputs(const std::vector<PlannedOutput>& outputs, bool probe) {
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = i + 1; j < outputs.size(); ++j)
      if (same_output_path(outputs[i].path, outputs[j].path))
        throw InputError(outputs[j].path, outputs[j].role,
                         "is also " + outputs[i].role + " (" + outputs[i].path + "): one command never writes two outputs "
                         "to one file; allowed: another path");
  for (const PlannedOutput& o : outputs)
    if (!o.is_input) check_output_path(o.path, o.role, o.format, probe);
}

bool same_output_path(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  // weakly_canonical fails on a name too long for the system (and gave two empty paths, "equal"):
  // then the absolute paths are compared as written, normalised.
  std::error_code ea, eb;
  const fs::path ca = fs::weakly_canonical(fs::absolute(a), ea), cb = fs::weakly_canonical(fs::absolute(b), eb);
  if (ea || eb) return fs::absolute(a).lexically_normal() == fs::absolute(b).lexically_normal();
  return ca == cb;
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
  const int fd = ::open(temp_.c_str(), O_WRONLY | O_TRUNC | O_NOFOLLOW | O_CLOEXEC);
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
