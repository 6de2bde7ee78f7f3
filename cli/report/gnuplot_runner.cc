#include "cli/report/gnuplot_runner.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>

extern char** environ;

namespace sn::report {
namespace {

// The last `lines` non-empty lines of a log file, joined with " | ".
std::string Tail(const std::filesystem::path& log, std::size_t lines) {
  std::ifstream in(log);
  std::vector<std::string> all;
  for (std::string line; std::getline(in, line);) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) all.push_back(line);
  }
  std::string out;
  const std::size_t first = all.size() > lines ? all.size() - lines : 0;
  for (std::size_t i = first; i < all.size(); ++i) {
    if (!out.empty()) out += " | ";
    out += all[i];
  }
  return out.empty() ? "(no output)" : out;
}

}  // namespace

Status RunGnuplot(const std::filesystem::path& script, const std::filesystem::path& log,
                  const GnuplotOptions& options) {
  posix_spawn_file_actions_t actions;
  if (posix_spawn_file_actions_init(&actions) != 0) {
    return InputError("gnuplot: cannot set up the child process");
  }
  const std::string log_path = log.string();
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);

  std::string exe = options.executable;
  std::string script_path = script.string();
  char* argv[] = {exe.data(), script_path.data(), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, exe.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    return InputError(fmt::format(
        "cannot run '{}' ({}); the report's figures need gnuplot (Debian package gnuplot-nox)", exe,
        std::strerror(rc)));
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      return InputError(fmt::format("gnuplot: waitpid failed: {}", std::strerror(errno)));
    }
  }
  if (WIFSIGNALED(status)) {
    return InputError(fmt::format("gnuplot killed by signal {} on {}: {}", WTERMSIG(status),
                                  script.string(), Tail(log, 4)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    // 127: the shell convention for "not found" that posix_spawnp's child reports.
    if (code == 127) {
      return InputError(fmt::format(
          "cannot run '{}'; the report's figures need gnuplot (Debian package gnuplot-nox)", exe));
    }
    return InputError(
        fmt::format("gnuplot exited with status {} on {}: {}", code, script.string(), Tail(log, 4)));
  }
  return {};
}

std::string GnuplotQuoted(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    switch (c) {
      case '\\': out += "\\\\"; break;
      case '"': out += "\\\""; break;
      case '\n': out += "\\n"; break;
      case '\t': out += ' '; break;
      case '\r': break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) break;  // other controls dropped
        out += c;
    }
  }
  out += '"';
  return out;
}

}  // namespace sn::report
