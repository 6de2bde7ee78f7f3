#include "lib/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace sn {
namespace {

std::string Errno() { return std::strerror(errno); }

}  // namespace

Status WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  static std::atomic<unsigned> counter{0};
  std::filesystem::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp-" +
                                                    std::to_string(static_cast<long>(::getpid())) + "-" +
                                                    std::to_string(counter.fetch_add(1)));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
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
  return MoveFileAtomically(tmp, path);
}

Status MoveFileAtomically(const std::filesystem::path& from, const std::filesystem::path& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const std::string why = Errno();
    ::unlink(from.c_str());
    return InputError(to.string() + ": cannot move the finished file into place: " + why);
  }
  return {};
}

Status CheckNotOverwriting(const std::filesystem::path& path, bool force) {
  std::error_code ec;
  if (!force && std::filesystem::exists(path, ec))
    return InputError(path.string() + ": exists; not overwritten (use --force to replace it)");
  return {};
}

}  // namespace sn
