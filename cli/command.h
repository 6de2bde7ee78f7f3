// Each subcommand lives in its own file and registers itself on the CLI11 app:
// it parses flags into an options struct, calls the libraries, writes the
// result and returns a Status; main() maps the error to the exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "lib/error.h"

namespace sn::cli {

struct Command {
  CLI::App* app = nullptr;
  std::function<Status()> run;
};

/// Flags every command shares.
struct CommonFlags {
  bool quiet = false;  ///< --quiet: no progress on stderr
};

void RegisterSimulateCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common);
void RegisterInfoCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common);
void RegisterImportCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common);
void RegisterAnalyzeCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common);
void RegisterFitCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common);
void RegisterValidateCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common);
void RegisterExportCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common);
void RegisterReportCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common);

/// The command line as typed (for provenance), set once by main().
const std::string& CommandLine();
void SetCommandLine(int argc, char** argv);
void RegisterRunCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common);
void RegisterFleetCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common);
void RegisterPlanCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common);

}  // namespace sn::cli
