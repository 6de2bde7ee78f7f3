#include "cli/file_digest.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <vector>

extern char** environ;

namespace sn::cli {

Expected<std::string> Sha256OfFile(const std::string& path) {
  int pipe_fds[2];
  if (pipe(pipe_fds) != 0) return InputError(path + ": cannot compute SHA-256 (pipe)");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", 0, 0);
  std::string program = "sha256sum", dashes = "--", file = path;
  std::vector<char*> argv{program.data(), dashes.data(), file.data(), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "sha256sum", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  std::string output;
  if (spawned == 0) {
    std::array<char, 256> buffer{};
    ssize_t got = 0;
    while ((got = read(pipe_fds[0], buffer.data(), buffer.size())) > 0) output.append(buffer.data(), static_cast<std::size_t>(got));
  }
  close(pipe_fds[0]);
  if (spawned != 0) return InputError(path + ": cannot compute SHA-256 (sha256sum not found)");
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || output.size() < 64)
    return InputError(path + ": sha256sum failed");
  return output.substr(0, 64);
}

}  // namespace sn::cli
