// RAII for HDF5 C-API identifiers, shared by the reader and the writer (the only
// files that include hdf5.h). Also silences the library's automatic error
// printing: libraries never print; failures become error values.
#pragma once

#include <hdf5.h>

#include <utility>

namespace sn::hdf5 {

class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      Reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  ~Handle() { Reset(); }
  void Reset() {
    if (id_ >= 0 && closer_ != nullptr) closer_(id_);
    id_ = H5I_INVALID_HID;
  }
  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

inline Handle File(hid_t id) { return {id, H5Fclose}; }
inline Handle Dataset(hid_t id) { return {id, H5Dclose}; }
inline Handle Dataspace(hid_t id) { return {id, H5Sclose}; }
inline Handle Datatype(hid_t id) { return {id, H5Tclose}; }
inline Handle Attribute(hid_t id) { return {id, H5Aclose}; }
inline Handle Group(hid_t id) { return {id, H5Gclose}; }
inline Handle Plist(hid_t id) { return {id, H5Pclose}; }
inline Handle Object(hid_t id) { return {id, H5Oclose}; }

/// Before the first HDF5 call of a thread: turns off HDF5's automatic error
/// stack printing for the thread and, once, the library's exit handler.
void PrepareThread();

}  // namespace sn::hdf5
