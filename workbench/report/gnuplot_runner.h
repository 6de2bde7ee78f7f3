// Runs gnuplot (Debian gnuplot-nox; terminals svg and pngcairo) as a child
// process on a script file. The report's only contact with the plotting engine.
#pragma once

#include <filesystem>
#include <string>

#include "lib/error.h"

namespace sn::report {

struct GnuplotOptions {
  /// Program name (searched in PATH) or path of the gnuplot executable.
  std::string executable = "gnuplot";
};

/// Runs `executable script` in the script's folder (the script names its
/// outputs relative to it), with stdin from /dev/null and stdout+stderr into
/// `log` (a file, created or truncated), waits for it, and checks the exit status.
/// Fails with an input error when gnuplot cannot be started (not installed),
/// is killed by a signal, or exits non-zero; the message carries the last lines
/// of its log (gnuplot names the script line and what is wrong).
Status RunGnuplot(const std::filesystem::path& script, const std::filesystem::path& log,
                  const GnuplotOptions& options = {});

/// Quotes text as a gnuplot single-quoted string (no command substitution, no
/// escapes but '' for a quote; control characters become spaces or are dropped).
/// Use with `noenhanced` for text from the JSON.
std::string GnuplotQuoted(std::string_view text);

}  // namespace sn::report
