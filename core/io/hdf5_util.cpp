#include "core/io/hdf5_util.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <stdexcept>

#include "core/io/output_file.hpp"
#include "core/scene/errors.hpp"

namespace vgas::h5 {
namespace {

// HDF5 prints its whole error stack (tens of lines) on every failure unless told not to; the
// setting is per thread in a thread-safe HDF5, hence once per thread.
void silence_error_printing() {
  thread_local bool silenced = false;
  if (!silenced) H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  silenced = true;
}

// The most specific entry of HDF5's error stack, e.g. "File too large" from the file driver, so
// the one-line message says why and not only which call.
std::string innermost_error() {
  std::string desc;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD,
           [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
             if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
             return 0;
           },
           &desc);
  H5Eclear2(H5E_DEFAULT);
  // The POSIX driver reports "... errno = 27, error message = 'File too large', ...": keep the message.
  const std::string tag = "error message = '";
  if (const auto at = desc.find(tag); at != std::string::npos) {
    const auto end = desc.find('\'', at + tag.size());
    desc = desc.substr(at + tag.size(), end == std::string::npos ? std::string::npos : end - at - tag.size());
  }
  if (const auto nl = desc.find('\n'); nl != std::string::npos) desc.resize(nl);
  return desc;
}

[[noreturn]] void fail(const std::string& what) {
  const std::string why = innermost_error();
  throw RuntimeFailure("HDF5: " + what + " failed" + (why.empty() ? "" : " (" + why + ")"));
}
hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) fail(what);
  return id;
}
void checked_status(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}
}  // namespace

Object::Object(hid_t id, herr_t (*closer)(hid_t), const std::string& what) : id_(checked(id, what)), closer_(closer) {}
Object::~Object() {
  if (id_ >= 0) closer_(id_);
}
void Object::close(const std::string& what) {
  const hid_t id = id_;
  id_ = -1;  // a failed close is not retried by the destructor
  checked_status(closer_(id), what);
}

Object create_file(const std::string& path) {
  silence_error_printing();
  return Object(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "creating " + path);
}
Object open_file_readonly(const std::string& path) {
  silence_error_printing();
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) throw InputError(path, "", "no such file");
  if (!S_ISREG(st.st_mode)) throw InputError(path, "", "is not a regular file; allowed: an HDF5 file written by vgas");
  if (H5Fis_hdf5(path.c_str()) <= 0) {  // H5Fis_accessible is HDF5 >= 1.12; Debian 12 has 1.10
    H5Eclear2(H5E_DEFAULT);
    throw InputError(path, "", "is not an HDF5 file; allowed: an HDF5 file written by vgas");
  }
  return Object(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "opening " + path);
}

void write_file_atomic(const std::string& path, const std::function<void(hid_t)>& fill) {
  try {
    AtomicOutput out(path);
    // The file is built in memory (HDF5's core driver, no backing store) and its image written with
    // plain, checked POSIX writes. Written by HDF5 straight to disk, a full disk failed inside
    // H5Fflush/H5Fclose and left HDF5 holding a half-closed file, which it flushed again at exit
    // and crashed (segfault, seen with a 4 KiB file-size limit). In memory, HDF5 never sees the disk.
    std::string image;
    {
      silence_error_printing();
      Object fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "H5Pcreate");
      checked_status(H5Pset_fapl_core(fapl.id(), 1 << 20, 0), "H5Pset_fapl_core");
      Object file(H5Fcreate(out.temp_path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id()), H5Fclose,
                  "creating " + out.temp_path() + " in memory");
      fill(file.id());
      checked_status(H5Fflush(file.id(), H5F_SCOPE_GLOBAL), "flushing");
      const ssize_t size = H5Fget_file_image(file.id(), nullptr, 0);
      if (size <= 0) fail("H5Fget_file_image");
      image.resize(static_cast<std::size_t>(size));
      if (H5Fget_file_image(file.id(), image.data(), image.size()) != size) fail("H5Fget_file_image");
      file.close("closing");
    }
    out.write(image);
    out.commit();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    const std::string what = e.what();
    if (what.rfind("cannot write ", 0) == 0) throw;  // AtomicOutput's own message names the path
    throw RuntimeFailure("cannot write " + path + ": " + what + "; the previous file (if any) is untouched");
  }
}

Object create_group(hid_t parent, const std::string& name) {
  Object plist(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "H5Pcreate");
  checked_status(H5Pset_create_intermediate_group(plist.id(), 1), "H5Pset_create_intermediate_group");
  return Object(H5Gcreate2(parent, name.c_str(), plist.id(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "creating group " + name);
}
Object open_group(hid_t parent, const std::string& name) {
  return Object(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose, "opening group " + name);
}
bool exists(hid_t parent, const std::string& name) {
  const htri_t found = H5Lexists(parent, name.c_str(), H5P_DEFAULT);
  checked_status(found < 0 ? -1 : 0, "looking up " + name);  // an error is not "absent"
  return found > 0;
}

std::vector<std::string> children(hid_t group) {
  std::vector<std::string> names;
  checked_status(H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr,
                            [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
                              static_cast<std::vector<std::string>*>(out)->push_back(name);
                              return 0;
                            },
                            &names),
                 "listing a group");
  return names;
}

void write_attr(hid_t obj, const std::string& name, double value) {
  Object space(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate");
  Object a(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "creating attribute " + name);
  checked_status(H5Awrite(a.id(), H5T_NATIVE_DOUBLE, &value), "writing attribute " + name);
}
void write_attr(hid_t obj, const std::string& name, const std::string& value) {
  Object type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy");
  checked_status(H5Tset_size(type.id(), value.empty() ? 1 : value.size()), "H5Tset_size");
  Object space(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate");
  Object a(H5Acreate2(obj, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "creating attribute " + name);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  checked_status(H5Awrite(a.id(), type.id(), padded.data()), "writing attribute " + name);
}
bool has_attr(hid_t obj, const std::string& name) {
  const htri_t found = H5Aexists(obj, name.c_str());
  checked_status(found < 0 ? -1 : 0, "looking up attribute " + name);
  return found > 0;
}
double read_attr_double(hid_t obj, const std::string& name) {
  Object a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "opening attribute " + name);
  double v = 0;
  checked_status(H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v), "reading attribute " + name);
  return v;
}
std::string read_attr_string(hid_t obj, const std::string& name) {
  Object a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "opening attribute " + name);
  Object type(H5Aget_type(a.id()), H5Tclose, "H5Aget_type");
  const std::size_t size = H5Tget_size(type.id());
  if (size == 0) fail("sizing attribute " + name);
  std::string s(size, '\0');
  checked_status(H5Aread(a.id(), type.id(), s.data()), "reading attribute " + name);
  if (const auto end = s.find('\0'); end != std::string::npos) s.resize(end);
  return s;
}
std::vector<std::string> attr_names(hid_t obj) {
  std::vector<std::string> names;
  checked_status(H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, nullptr,
                             [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
                               static_cast<std::vector<std::string>*>(out)->push_back(name);
                               return 0;
                             },
                             &names),
                 "listing attributes");
  return names;
}

void write_vector(hid_t group, const std::string& name, const std::vector<double>& v) {
  const hsize_t n = v.size();
  Object space(H5Screate_simple(1, &n, nullptr), H5Sclose, "H5Screate_simple");
  // Every dataset carries a Fletcher32 checksum, checked by HDF5 on every read (issue 29: a flipped
  // bit in a stored P went into the CSV and the fits). The filter needs chunks: one chunk up to
  // 2^24 values (128 MiB, under HDF5's 4 GiB chunk limit). An empty dataset holds nothing to check.
  Object dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "H5Pcreate");
  if (n > 0) {
    const hsize_t chunk = std::min<hsize_t>(n, hsize_t(1) << 24);
    checked_status(H5Pset_chunk(dcpl.id(), 1, &chunk), "H5Pset_chunk");
    checked_status(H5Pset_fletcher32(dcpl.id()), "H5Pset_fletcher32");
  }
  Object d(H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT), H5Dclose,
           "creating dataset " + name);
  if (n) checked_status(H5Dwrite(d.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "writing " + name);
}
std::vector<double> read_vector(hid_t group, const std::string& name) {
  Object d(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose, "opening dataset " + name);
  Object space(H5Dget_space(d.id()), H5Sclose, "H5Dget_space");
  const hssize_t points = H5Sget_simple_extent_npoints(space.id());
  if (points < 0) fail("sizing dataset " + name);
  std::vector<double> v(static_cast<std::size_t>(points));
  if (!v.empty() && H5Dread(d.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0) {
    Object dcpl(H5Dget_create_plist(d.id()), H5Pclose, "H5Dget_create_plist");
    unsigned flags = 0;
    const bool checked = H5Pget_filter_by_id2(dcpl.id(), H5Z_FILTER_FLETCHER32, &flags, nullptr, nullptr, 0, nullptr, nullptr) >= 0;
    fail("reading dataset " + name +
         (checked ? ": its Fletcher32 checksum does not match (the stored data are corrupted)" : std::string()));
  }
  return v;
}

void write_int_attr(hid_t obj, const std::string& name, const std::vector<int>& values, bool scalar) {
  if (scalar && values.size() != 1) throw std::logic_error("write_int_attr: a scalar takes one value");
  const hsize_t n = values.size();
  Object space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose, "H5Screate");
  Object a(H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT, space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "creating attribute " + name);
  checked_status(H5Awrite(a.id(), H5T_NATIVE_INT, values.data()), "writing attribute " + name);
}

void write_string_array_attr(hid_t obj, const std::string& name, const std::vector<std::string>& values) {
  std::size_t width = 1;
  for (auto& v : values) width = std::max(width, v.size());
  std::string packed(width * values.size(), '\0');  // fixed-length, NUL-padded
  for (std::size_t i = 0; i < values.size(); ++i) packed.replace(i * width, values[i].size(), values[i]);
  Object type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy");
  checked_status(H5Tset_size(type.id(), width), "H5Tset_size");
  checked_status(H5Tset_strpad(type.id(), H5T_STR_NULLPAD), "H5Tset_strpad");
  const hsize_t n = values.size();
  Object space(H5Screate_simple(1, &n, nullptr), H5Sclose, "H5Screate_simple");
  Object a(H5Acreate2(obj, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "creating attribute " + name);
  checked_status(H5Awrite(a.id(), type.id(), packed.data()), "writing attribute " + name);
}

void write_vlen_string_attr(hid_t obj, const std::string& name, const std::string& value) {
  Object type(H5Tcopy(H5T_C_S1), H5Tclose, "H5Tcopy");
  checked_status(H5Tset_size(type.id(), H5T_VARIABLE), "H5Tset_size");
  checked_status(H5Tset_cset(type.id(), H5T_CSET_ASCII), "H5Tset_cset");
  Object space(H5Screate(H5S_SCALAR), H5Sclose, "H5Screate");
  Object a(H5Acreate2(obj, name.c_str(), type.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "creating attribute " + name);
  const char* text = value.c_str();
  checked_status(H5Awrite(a.id(), type.id(), &text), "writing attribute " + name);
}

void write_array(hid_t group, const std::string& name, const std::vector<double>& values, const std::vector<hsize_t>& shape) {
  hsize_t points = 1;
  for (hsize_t n : shape) points *= n;
  if (points != values.size()) throw std::logic_error("write_array: " + name + " has a shape of another size");
  Object space(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), H5Sclose, "H5Screate_simple");
  Object d(H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
           "creating dataset " + name);
  if (points) checked_status(H5Dwrite(d.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "writing " + name);
}

void write_int64_vector(hid_t group, const std::string& name, const std::vector<long long>& values) {
  const hsize_t n = values.size();
  Object space(H5Screate_simple(1, &n, nullptr), H5Sclose, "H5Screate_simple");
  Object d(H5Dcreate2(group, name.c_str(), H5T_NATIVE_LLONG, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
           "creating dataset " + name);
  if (n) checked_status(H5Dwrite(d.id(), H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "writing " + name);
}

void hard_link(hid_t group, const std::string& target, const std::string& link_name) {
  checked_status(H5Lcreate_hard(group, target.c_str(), group, link_name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                 "linking " + link_name + " to " + target);
}

}  // namespace vgas::h5
