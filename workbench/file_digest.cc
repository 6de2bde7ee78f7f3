#include "workbench/file_digest.h"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "lib/child_process.h"

namespace sn {

namespace {

// One tool's digest of `path`: its stdout (64 hex digits first), or nullopt
// when the tool is not installed or fails.
std::optional<std::string> DigestBy(const std::vector<std::string>& argv) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) return std::nullopt;
  // Started like every child (lib/child_process.h): an argument vector, and
  // stopped with us when we are interrupted. Its 64 hex digits and the name fit
  // in the pipe's buffer.
  ChildOptions child;
  child.stdout_fd = pipe_fds[1];
  auto ended = RunChildProcess(argv, child);
  ::close(pipe_fds[1]);
  std::string output;
  std::array<char, 256> buffer{};
  ssize_t got = 0;
  while ((got = ::read(pipe_fds[0], buffer.data(), buffer.size())) > 0)
    output.append(buffer.data(), static_cast<std::size_t>(got));
  ::close(pipe_fds[0]);
  if (!ended || !ended->ok() || output.size() < 64) return std::nullopt;
  return output.substr(0, 64);
}

}  // namespace

Expected<std::string> Sha256OfFile(const std::string& path) {
  // OpenSSL's digest uses the CPU's SHA instructions (about 5x coreutils' on a
  // long recording, which it reads beside the analysis); coreutils' sha256sum
  // when openssl is not installed. Both print the same lower-case hex digits.
  if (auto digest = DigestBy({"openssl", "dgst", "-sha256", "-r", "--", path})) return *digest;
  if (auto digest = DigestBy({"sha256sum", "--", path})) return *digest;
  return InputError(path + ": cannot compute SHA-256 (neither openssl nor sha256sum ran)");
}

}  // namespace sn
