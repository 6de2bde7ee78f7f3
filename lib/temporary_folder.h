// A private temporary folder inside a destination folder (same file system, so
// what is built in it can be renamed into place atomically), removed with its
// content when the owner ends, and registered for the interruption handler
// (lib/cleanup_registry.h) while it exists.
#pragma once

#include <filesystem>
#include <string>

#include "lib/cleanup_registry.h"
#include "lib/error.h"

namespace sn {

class TemporaryFolder {
 public:
  /// mkdtemp(parent / ("." + prefix + "-XXXXXX")), mode 0700.
  static Expected<TemporaryFolder> Create(const std::filesystem::path& parent, const std::string& prefix);
  TemporaryFolder(TemporaryFolder&& other) noexcept;
  TemporaryFolder& operator=(TemporaryFolder&&) = delete;
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  ~TemporaryFolder();
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  explicit TemporaryFolder(std::filesystem::path path);
  std::filesystem::path path_;
  RegisteredTemporary registration_;
};

}  // namespace sn
