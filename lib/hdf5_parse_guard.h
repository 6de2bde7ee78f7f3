// Which file, if any, the calling thread is handing to libhdf5 to parse. libhdf5
// 1.10.8 can crash on corrupted metadata of files without checksums
// (tests/fuzz/upstream/README.md); the executable's crash handler uses this to
// turn such a crash into the input error it is, naming the file, instead of
// reporting a crash of the tool. Set by the recording reader around its HDF5 calls.
#pragma once

namespace sn {

class Hdf5ParseScope {
 public:
  explicit Hdf5ParseScope(const char* file_path);
  Hdf5ParseScope(const Hdf5ParseScope&) = delete;
  Hdf5ParseScope& operator=(const Hdf5ParseScope&) = delete;
  ~Hdf5ParseScope();

 private:
  const char* previous_;
};

/// The file the calling thread is parsing through libhdf5, or nullptr.
/// Async-signal-safe (a thread-local pointer).
const char* FileBeingParsedByHdf5();

}  // namespace sn
