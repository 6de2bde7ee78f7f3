#include "lib/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>

#include "lib/cleanup_registry.h"

extern char** environ;

namespace sn {
namespace {

// posix_spawn's attributes and file actions, destroyed on every path.
struct SpawnSetup {
  posix_spawn_file_actions_t actions;
  posix_spawnattr_t attributes;
  bool have_actions = false, have_attributes = false;
  ~SpawnSetup() {
    if (have_actions) posix_spawn_file_actions_destroy(&actions);
    if (have_attributes) posix_spawnattr_destroy(&attributes);
  }
};

}  // namespace

Expected<ChildExit> RunChildProcess(const std::vector<std::string>& argv, const ChildOptions& options) {
  if (argv.empty() || argv.front().empty()) return InputError("no program to run");
  SpawnSetup setup;
  setup.have_actions = posix_spawn_file_actions_init(&setup.actions) == 0;
  setup.have_attributes = posix_spawnattr_init(&setup.attributes) == 0;
  if (!setup.have_actions || !setup.have_attributes)
    return InputError(argv.front() + ": cannot set up a child process");
  const std::string log = options.output_log.string();
  const std::string cwd = options.working_directory.string();
  posix_spawn_file_actions_addopen(&setup.actions, 0, "/dev/null", O_RDONLY, 0);
  if (options.stdout_fd >= 0) {
    posix_spawn_file_actions_adddup2(&setup.actions, options.stdout_fd, 1);
    posix_spawn_file_actions_addopen(&setup.actions, 2, "/dev/null", O_WRONLY, 0);
  } else if (!log.empty()) {
    posix_spawn_file_actions_addopen(&setup.actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&setup.actions, 1, 2);
  }
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&setup.actions, cwd.c_str());
  // The interruption handler blocks SIGINT/SIGTERM/SIGHUP and we ignore SIGPIPE;
  // a child must not inherit either.
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ}) sigaddset(&defaults, s);
  posix_spawnattr_setsigmask(&setup.attributes, &none);
  posix_spawnattr_setsigdefault(&setup.attributes, &defaults);
  posix_spawnattr_setflags(&setup.attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  std::vector<std::string> storage(argv);
  std::vector<char*> args;
  for (std::string& a : storage) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, storage.front().c_str(), &setup.actions, &setup.attributes, args.data(), environ);
  if (rc != 0) return InputError(argv.front() + ": cannot start (" + std::strerror(rc) + ")");
  RegisteredChild registered(pid);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return InputError(argv.front() + ": waitpid failed: " + std::strerror(errno));
  }
  if (WIFSIGNALED(status)) return ChildExit{true, WTERMSIG(status)};
  return ChildExit{false, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

}  // namespace sn
