#include "workbench/report/gnuplot_runner.h"

#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>

#include "lib/child_process.h"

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
  // The script runs in its own folder and names its outputs relative to it, so
  // no path a user chose is ever part of gnuplot's input.
  ChildOptions child;
  child.working_directory = script.parent_path();
  child.output_log = log;
  auto ended = RunChildProcess({options.executable, script.filename().string()}, child);
  if (!ended) {
    return InputError(
        fmt::format("{}; the report's figures need gnuplot (Debian package gnuplot-nox)", ended.error().message));
  }
  if (ended->signaled) {
    return InputError(fmt::format("gnuplot killed by signal {} on {}: {}", ended->code, script.string(), Tail(log, 4)));
  }
  if (ended->code != 0) {
    // 127: the shell convention for "not found" that posix_spawnp's child reports.
    if (ended->code == 127) {
      return InputError(fmt::format("cannot run '{}'; the report's figures need gnuplot (Debian package gnuplot-nox)",
                                    options.executable));
    }
    return InputError(
        fmt::format("gnuplot exited with status {} on {}: {}", ended->code, script.string(), Tail(log, 4)));
  }
  return {};
}

std::string GnuplotQuoted(std::string_view text) {
  // Single quotes: gnuplot substitutes backquoted commands inside double-quoted
  // strings but takes single-quoted ones literally; the only escape there is ''
  // for a quote. Line breaks cannot occur in such a string: they become spaces.
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') {
      out += "''";
    } else if (c == '\n' || c == '\t' || c == '\r') {
      out += ' ';
    } else if (static_cast<unsigned char>(c) >= 0x20 && c != 0x7f) {
      out += c;
    }
  }
  out += '\'';
  return out;
}

}  // namespace sn::report
