// Which file, if any, the calling thread is handing to a third-party parser,
// and which one. libhdf5 1.10.8 can crash on corrupted metadata of files
// without checksums, and librosbag does not bounds-check the offsets inside a
// bag's chunks (tests/fuzz/upstream/README.md); the executable's crash handler
// uses this to turn such a crash into the input error it is, naming the file
// and the library, instead of reporting a crash of the tool. Set by the
// recording reader around its HDF5 calls and by the ROS 1 bag reader around
// librosbag's.
#pragma once

namespace sn {

class UpstreamParseScope {
 public:
  /// `library` and `file_path` must outlive the scope (string literals, the caller's path).
  UpstreamParseScope(const char* library, const char* file_path);
  UpstreamParseScope(const UpstreamParseScope&) = delete;
  UpstreamParseScope& operator=(const UpstreamParseScope&) = delete;
  ~UpstreamParseScope();

 private:
  const char* previous_library_;
  const char* previous_file_;
};

/// The file the calling thread is parsing through a third-party library, or
/// nullptr. Async-signal-safe (thread-local pointers).
const char* FileBeingParsedUpstream();
/// The library parsing it ("libhdf5", "librosbag"), or nullptr.
const char* LibraryParsingUpstream();

}  // namespace sn
