#pragma once
// Thin RAII helpers over the HDF5 C API, shared by result files and scan files. Every call is
// checked once here (a failure throws RuntimeFailure naming the call and HDF5's innermost reason,
// on one line: HDF5's own printing of its error stack is switched off in every thread that opens
// or creates a file through these helpers).
#include <hdf5.h>

#include <functional>
#include <string>
#include <vector>

namespace vgas::h5 {

class Object {  // owns an HDF5 id and closes it
 public:
  Object(hid_t id, herr_t (*closer)(hid_t), const std::string& what);
  Object(Object&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;
  ~Object();  // unchecked: only reached on a path that already failed, or after close()
  hid_t id() const { return id_; }
  void close(const std::string& what);  // checked close

 private:
  hid_t id_;
  herr_t (*closer_)(hid_t);
};

Object create_file(const std::string& path);  // truncates
// InputError when `path` is missing, not a regular file or not an HDF5 file.
Object open_file_readonly(const std::string& path);

// Writes an HDF5 file that cannot be lost or half-written (core/io/output_file.hpp): `fill` writes
// into a file built in memory, whose image is written to a temporary beside `path` (every write
// and the close checked), synced and renamed over `path`. On any failure the old file is
// untouched, the temporary removed, and a RuntimeFailure names `path` and the reason. The whole
// file is held in memory once while it is written.
void write_file_atomic(const std::string& path, const std::function<void(hid_t file)>& fill);
Object create_group(hid_t parent, const std::string& name);  // intermediate groups created too
Object open_group(hid_t parent, const std::string& name);
bool exists(hid_t parent, const std::string& name);
std::vector<std::string> children(hid_t group);

void write_attr(hid_t obj, const std::string& name, double value);
void write_attr(hid_t obj, const std::string& name, const std::string& value);
bool has_attr(hid_t obj, const std::string& name);
double read_attr_double(hid_t obj, const std::string& name);
std::string read_attr_string(hid_t obj, const std::string& name);
std::vector<std::string> attr_names(hid_t obj);

void write_vector(hid_t group, const std::string& name, const std::vector<double>& values);
std::vector<double> read_vector(hid_t group, const std::string& name);

// For layouts of other programs (core/io/h5md_trajectory.hpp): integer attributes (a scalar or a
// rank-1 array), a rank-1 array of fixed-length strings, a variable-length ASCII string, a double
// dataset of any shape (`values` in C order), a 64-bit integer vector, a hard link.
void write_int_attr(hid_t obj, const std::string& name, const std::vector<int>& values, bool scalar);
void write_string_array_attr(hid_t obj, const std::string& name, const std::vector<std::string>& values);
void write_vlen_string_attr(hid_t obj, const std::string& name, const std::string& value);
void write_array(hid_t group, const std::string& name, const std::vector<double>& values, const std::vector<hsize_t>& shape);
void write_int64_vector(hid_t group, const std::string& name, const std::vector<long long>& values);
void hard_link(hid_t group, const std::string& target, const std::string& link_name);

}  // namespace vgas::h5
