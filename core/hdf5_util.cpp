#include "core/hdf5_util.hpp"

#include "core/errors.hpp"

namespace vgas::h5 {
namespace {
hid_t checked(hid_t id, const std::string& what) {
  if (id < 0) throw RuntimeFailure("HDF5: " + what + " failed");
  return id;
}
void checked_status(herr_t status, const std::string& what) {
  if (status < 0) throw RuntimeFailure("HDF5: " + what + " failed");
}
}  // namespace

Object::Object(hid_t id, herr_t (*closer)(hid_t), const std::string& what) : id_(checked(id, what)), closer_(closer) {}
Object::~Object() {
  if (id_ >= 0) closer_(id_);
}

Object create_file(const std::string& path) {
  return Object(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "creating " + path);
}
Object open_file_readonly(const std::string& path) {
  return Object(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "opening " + path);
}
Object create_group(hid_t parent, const std::string& name) {
  Object plist(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "H5Pcreate");
  checked_status(H5Pset_create_intermediate_group(plist.id(), 1), "H5Pset_create_intermediate_group");
  return Object(H5Gcreate2(parent, name.c_str(), plist.id(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "creating group " + name);
}
Object open_group(hid_t parent, const std::string& name) {
  return Object(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose, "opening group " + name);
}
bool exists(hid_t parent, const std::string& name) { return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0; }

std::vector<std::string> children(hid_t group) {
  std::vector<std::string> names;
  H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr,
             [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
               static_cast<std::vector<std::string>*>(out)->push_back(name);
               return 0;
             },
             &names);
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
bool has_attr(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }
double read_attr_double(hid_t obj, const std::string& name) {
  Object a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "opening attribute " + name);
  double v = 0;
  checked_status(H5Aread(a.id(), H5T_NATIVE_DOUBLE, &v), "reading attribute " + name);
  return v;
}
std::string read_attr_string(hid_t obj, const std::string& name) {
  Object a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "opening attribute " + name);
  Object type(H5Aget_type(a.id()), H5Tclose, "H5Aget_type");
  std::string s(H5Tget_size(type.id()), '\0');
  checked_status(H5Aread(a.id(), type.id(), s.data()), "reading attribute " + name);
  if (const auto end = s.find('\0'); end != std::string::npos) s.resize(end);
  return s;
}
std::vector<std::string> attr_names(hid_t obj) {
  std::vector<std::string> names;
  H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, nullptr,
              [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
                static_cast<std::vector<std::string>*>(out)->push_back(name);
                return 0;
              },
              &names);
  return names;
}

void write_vector(hid_t group, const std::string& name, const std::vector<double>& v) {
  const hsize_t n = v.size();
  Object space(H5Screate_simple(1, &n, nullptr), H5Sclose, "H5Screate_simple");
  Object d(H5Dcreate2(group, name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
           "creating dataset " + name);
  if (n) checked_status(H5Dwrite(d.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "writing " + name);
}
std::vector<double> read_vector(hid_t group, const std::string& name) {
  Object d(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose, "opening dataset " + name);
  Object space(H5Dget_space(d.id()), H5Sclose, "H5Dget_space");
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id())));
  if (!v.empty())
    checked_status(H5Dread(d.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "reading " + name);
  return v;
}

}  // namespace vgas::h5
