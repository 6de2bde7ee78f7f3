#include "lib/temporary_folder.h"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace sn {

Expected<TemporaryFolder> TemporaryFolder::Create(const std::filesystem::path& parent, const std::string& prefix) {
  std::string templ = (parent / ("." + prefix + "-XXXXXX")).string();
  if (::mkdtemp(templ.data()) == nullptr)
    return InputError(parent.string() + ": cannot create a temporary folder: " + std::strerror(errno));
  return TemporaryFolder(templ);
}

TemporaryFolder::TemporaryFolder(std::filesystem::path path) : path_(std::move(path)), registration_(path_) {}

TemporaryFolder::TemporaryFolder(TemporaryFolder&& other) noexcept
    : path_(std::exchange(other.path_, {})), registration_(std::move(other.registration_)) {}

TemporaryFolder::~TemporaryFolder() {
  if (path_.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace sn
