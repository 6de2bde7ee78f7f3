// Writes small, deliberately odd HDF5 files for the reader tests with the raw
// C API (so the tests do not depend on the project's own writer).
#pragma once

#include <hdf5.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sn::test {

class H5Fixture {
 public:
  explicit H5Fixture(const std::string& path) : path_(path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  }
  ~H5Fixture() { Close(); }
  void Close() {
    if (file_ >= 0) H5Fclose(file_);
    file_ = -1;
  }
  template <typename T>
  void Dataset(const std::string& name, const std::vector<hsize_t>& dims, const std::vector<T>& values, hid_t type) {
    hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(lcpl, 1);
    hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    hid_t ds = H5Dcreate2(file_, name.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
    if (!values.empty()) H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(ds);
    H5Sclose(space);
    H5Pclose(lcpl);
  }
  void Doubles(const std::string& name, const std::vector<hsize_t>& dims, const std::vector<double>& v) {
    Dataset(name, dims, v, H5T_NATIVE_DOUBLE);
  }
  void Floats(const std::string& name, const std::vector<hsize_t>& dims, const std::vector<float>& v) {
    Dataset(name, dims, v, H5T_NATIVE_FLOAT);
  }
  void Int16(const std::string& name, const std::vector<hsize_t>& dims, const std::vector<std::int16_t>& v) {
    Dataset(name, dims, v, H5T_NATIVE_INT16);
  }
  void Strings(const std::string& name, std::size_t count) {
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 8);
    std::vector<char> data(count * 8, 'a');
    hsize_t dims[1] = {count};
    hid_t space = H5Screate_simple(1, dims, nullptr);
    hid_t ds = H5Dcreate2(file_, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
    H5Dclose(ds);
    H5Sclose(space);
    H5Tclose(type);
  }
  void Attribute(const std::string& object, const std::string& name, double value) {
    hid_t obj = H5Oopen(file_, object.c_str(), H5P_DEFAULT);
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t attr = H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attr, H5T_NATIVE_DOUBLE, &value);
    H5Aclose(attr);
    H5Sclose(space);
    H5Oclose(obj);
  }
  /// Fixed-length string attribute (as h5py and MATLAB often write them).
  void Attribute(const std::string& object, const std::string& name, const std::string& value) {
    hid_t obj = H5Oopen(file_, object.c_str(), H5P_DEFAULT);
    hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.size());
    hid_t space = H5Screate(H5S_SCALAR);
    hid_t attr = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(attr, type, value.data());
    H5Aclose(attr);
    H5Sclose(space);
    H5Tclose(type);
    H5Oclose(obj);
  }

 private:
  std::string path_;
  hid_t file_ = -1;
};

/// A fresh scratch folder per test.
inline std::filesystem::path ScratchDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("sensornoise-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace sn::test
