#include "core/io/result_image.hpp"

#include <hdf5.h>

#include <atomic>

#include "core/io/hdf5_util.hpp"
#include "core/io/result_io.hpp"
#include "core/scene/errors.hpp"

namespace vgas {
namespace {

// The core driver needs a file name even without a backing store; one name per image keeps two
// images open at once apart in HDF5's list of open files.
std::string image_name() {
  static std::atomic<unsigned long> counter{0};
  return "vgas-result-image-" + std::to_string(counter++);
}

void check(herr_t status, const char* what) {
  if (status < 0) throw RuntimeFailure(std::string("HDF5: ") + what + " failed (result image)");
}

}  // namespace

std::string result_to_image(const Result& result) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  h5::Object fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "H5Pcreate");
  check(H5Pset_fapl_core(fapl.id(), 1 << 16, 0), "H5Pset_fapl_core");
  h5::Object file(H5Fcreate(image_name().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.id()), H5Fclose,
                  "creating a result image");
  write_result(file.id(), result);
  check(H5Fflush(file.id(), H5F_SCOPE_GLOBAL), "H5Fflush");
  const ssize_t size = H5Fget_file_image(file.id(), nullptr, 0);
  if (size <= 0) throw RuntimeFailure("HDF5: H5Fget_file_image failed (result image)");
  std::string image(static_cast<std::size_t>(size), '\0');
  if (H5Fget_file_image(file.id(), image.data(), image.size()) != size)
    throw RuntimeFailure("HDF5: H5Fget_file_image failed (result image)");
  file.close("closing a result image");
  return image;
}

Result result_from_image(const std::string& image, const SceneSections& levels) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  h5::Object fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "H5Pcreate");
  check(H5Pset_fapl_core(fapl.id(), 1 << 16, 0), "H5Pset_fapl_core");
  // HDF5 copies the buffer; it is not modified.
  check(H5Pset_file_image(fapl.id(), const_cast<char*>(image.data()), image.size()), "H5Pset_file_image");
  h5::Object file(H5Fopen(image_name().c_str(), H5F_ACC_RDONLY, fapl.id()), H5Fclose, "opening a result image");
  return read_result(file.id(), levels);
}

}  // namespace vgas
