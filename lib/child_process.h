// Running another program (gnuplot, the tool itself for `run --demo`) with an
// argument vector: no shell ever parses a command line, so no name or text
// given by a user can become a command.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "lib/error.h"

namespace sn {

struct ChildOptions {
  /// Working directory of the child; empty = ours.
  std::filesystem::path working_directory;
  /// The child's stdout and stderr go into this file (created or truncated);
  /// empty = ours. Its stdin is always /dev/null.
  std::filesystem::path output_log;
  /// When >= 0, the child's stdout is this descriptor (a pipe with room for all
  /// it writes: the call returns only after the child ended); stderr /dev/null.
  int stdout_fd = -1;
};

struct ChildExit {
  bool signaled = false;  ///< ended by a signal
  int code = 0;           ///< exit status, or the signal number when signaled
  [[nodiscard]] bool ok() const { return !signaled && code == 0; }
};

/// Starts argv[0] (searched in PATH when it has no slash) with `argv`, waits for
/// it and returns how it ended. The child starts with default signal handling
/// (whatever we block or ignore) and is registered for the interruption handler
/// (lib/cleanup_registry.h) while it runs. An input error when it cannot start.
Expected<ChildExit> RunChildProcess(const std::vector<std::string>& argv, const ChildOptions& options = {});

}  // namespace sn
