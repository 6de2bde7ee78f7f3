#include "lib/workbench/file_digest.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <vector>

#include "lib/child_process.h"

namespace sn {

Expected<std::string> Sha256OfFile(const std::string& path) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) return InputError(path + ": cannot compute SHA-256 (pipe)");
  // coreutils' sha256sum, started like every child (lib/child_process.h): an
  // argument vector, and stopped with us when we are interrupted. Its 64 hex
  // digits and the name fit in the pipe's buffer.
  ChildOptions child;
  child.stdout_fd = pipe_fds[1];
  auto ended = RunChildProcess({"sha256sum", "--", path}, child);
  ::close(pipe_fds[1]);
  std::string output;
  std::array<char, 256> buffer{};
  ssize_t got = 0;
  while ((got = ::read(pipe_fds[0], buffer.data(), buffer.size())) > 0) output.append(buffer.data(), static_cast<std::size_t>(got));
  ::close(pipe_fds[0]);
  if (!ended) return InputError(path + ": cannot compute SHA-256 (sha256sum not found)");
  if (!ended->ok() || output.size() < 64) return InputError(path + ": sha256sum failed");
  return output.substr(0, 64);
}

}  // namespace sn
