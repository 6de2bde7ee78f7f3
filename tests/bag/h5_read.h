// Reads back a recording with the raw HDF5 C API (not the project's reader),
// for the tests of what `import BAG` writes.
#pragma once

#include <hdf5.h>

#include <string>
#include <vector>

namespace sn::test {

struct H5Doubles {
  bool found = false;
  std::vector<hsize_t> dims;
  std::vector<double> values;  // row-major
  std::string units;           // "" when the dataset has no units attribute
  bool has_units = false;
};

class H5Reader {
 public:
  explicit H5Reader(const std::string& path) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  }
  ~H5Reader() {
    if (file_ >= 0) H5Fclose(file_);
  }
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;
  bool ok() const { return file_ >= 0; }

  bool Exists(const std::string& name) const { return H5Lexists(file_, name.c_str(), H5P_DEFAULT) > 0; }

  H5Doubles Doubles(const std::string& name) const {
    H5Doubles out;
    if (!Exists(name)) return out;
    hid_t ds = H5Dopen2(file_, name.c_str(), H5P_DEFAULT);
    if (ds < 0) return out;
    hid_t space = H5Dget_space(ds);
    const int rank = H5Sget_simple_extent_ndims(space);
    out.dims.resize(static_cast<std::size_t>(rank > 0 ? rank : 0));
    if (rank > 0) H5Sget_simple_extent_dims(space, out.dims.data(), nullptr);
    H5Sclose(space);
    hsize_t n = 1;
    for (hsize_t d : out.dims) n *= d;
    out.values.resize(n);
    out.found = n == 0 || H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()) >= 0;
    out.has_units = StringAttribute(ds, "units", out.units);
    H5Dclose(ds);
    return out;
  }

  /// A string attribute of the root group (fixed or variable length); false when absent.
  bool RootAttribute(const std::string& name, std::string& value) const { return StringAttribute(file_, name, value); }

 private:
  static bool StringAttribute(hid_t object, const std::string& name, std::string& value) {
    if (H5Aexists(object, name.c_str()) <= 0) return false;
    hid_t attr = H5Aopen(object, name.c_str(), H5P_DEFAULT);
    hid_t type = H5Aget_type(attr);
    bool ok = H5Tget_class(type) == H5T_STRING;
    if (ok && H5Tis_variable_str(type) > 0) {
      hid_t mem = H5Tcopy(H5T_C_S1);
      H5Tset_size(mem, H5T_VARIABLE);
      H5Tset_cset(mem, H5Tget_cset(type));  // HDF5 does not convert between ASCII and UTF-8
      char* text = nullptr;
      ok = H5Aread(attr, mem, &text) >= 0 && text;
      if (ok) value = text;
      if (text) H5free_memory(text);
      H5Tclose(mem);
    } else if (ok) {
      const std::size_t size = H5Tget_size(type);
      std::string buf(size, '\0');
      hid_t mem = H5Tcopy(H5T_C_S1);
      H5Tset_size(mem, size);
      H5Tset_cset(mem, H5Tget_cset(type));
      ok = H5Aread(attr, mem, buf.data()) >= 0;
      H5Tclose(mem);
      // Fixed-length strings may be NUL padded.
      if (ok) value = buf.substr(0, buf.find('\0'));
    }
    H5Tclose(type);
    H5Aclose(attr);
    return ok;
  }

  hid_t file_ = -1;
};

}  // namespace sn::test
