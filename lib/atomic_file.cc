#include "lib/atomic_file.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <string>

#include "lib/cleanup_registry.h"

namespace sn {
namespace {

std::string Errno() { return std::strerror(errno); }

// rename(2) that never replaces: RENAME_NOREPLACE where the file system has it,
// else link + unlink (a hard link fails with EEXIST just the same).
int RenameNoReplace(const char* from, const char* to) {
  if (::renameat2(AT_FDCWD, from, AT_FDCWD, to, RENAME_NOREPLACE) == 0) return 0;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) return -1;
  if (::link(from, to) != 0) return -1;
  ::unlink(from);
  return 0;
}

}  // namespace

std::filesystem::path TemporarySibling(const std::filesystem::path& target) {
  static std::atomic<unsigned> counter{0};
  std::string stem = target.filename().string();
  if (stem.size() > 64) stem.resize(64);
  return target.parent_path() / ("." + stem + ".tmp-" + std::to_string(static_cast<long>(::getpid())) + "-" +
                                 std::to_string(counter.fetch_add(1)));
}

Status WriteFileAtomically(const std::filesystem::path& path, std::string_view content, Replace replace) {
  const std::filesystem::path tmp = TemporarySibling(path);
  RegisteredTemporary registered(tmp);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) return InputError(path.string() + ": cannot create the file: " + Errno());
  std::size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = Errno();
      ::close(fd);
      ::unlink(tmp.c_str());
      return InputError(path.string() + ": write failed: " + why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = Errno();
    ::unlink(tmp.c_str());
    return InputError(path.string() + ": flush failed: " + why);
  }
  return MoveFileAtomically(tmp, path, replace);
}

Status MoveFileAtomically(const std::filesystem::path& from, const std::filesystem::path& to, Replace replace) {
  const int rc =
      replace == Replace::kYes ? std::rename(from.c_str(), to.c_str()) : RenameNoReplace(from.c_str(), to.c_str());
  if (rc != 0) {
    const int err = errno;
    ::unlink(from.c_str());
    if (err == EEXIST)
      return InputError(to.string() + ": exists (written by another process meanwhile?); not overwritten");
    return InputError(to.string() + ": cannot move the finished file into place: " + std::strerror(err));
  }
  return {};
}

bool SameFile(const std::filesystem::path& a, const std::filesystem::path& b) {
  struct stat sa {
  }, sb{};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

Status CheckOutputPath(const std::filesystem::path& path, bool force,
                       std::initializer_list<std::filesystem::path> inputs) {
  if (path.empty()) return UsageError("the output name is empty");
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return InputError(path.string() + ": is a folder; give a file name");
  for (const auto& input : inputs) {
    if (!input.empty() && SameFile(path, input))
      return InputError(path.string() + ": is the input " + input.string() + "; write the output elsewhere");
  }
  if (!force && std::filesystem::exists(std::filesystem::symlink_status(path, ec)))
    return InputError(path.string() + ": exists; not overwritten (use --force to replace it)");
  return {};
}

}  // namespace sn
