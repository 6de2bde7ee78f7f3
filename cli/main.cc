// sensornoise: characterise the stochastic errors of inertial sensors.
// main() parses, dispatches to one subcommand, and maps errors to the
// contract's exit codes (docs/formats.md, Model spec): 0 ok, 2 usage, 3 input,
// 4 numerical, 5 strict validation failed. One line on stderr per failure.
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "cli/command.h"

namespace sn::cli {
const char* Version() { return SN_VERSION; }
namespace {
std::string& CommandLineStorage() {
  static std::string text;
  return text;
}
}  // namespace
const std::string& CommandLine() { return CommandLineStorage(); }
void SetCommandLine(int argc, char** argv) {
  std::string& text = CommandLineStorage();
  for (int i = 0; i < argc; ++i) text += (i ? " " : "") + std::string(argv[i]);
}
}  // namespace sn::cli

int main(int argc, char** argv) {
  using namespace sn::cli;
  CLI::App app{"sensornoise: characterise inertial-sensor noise (Allan variance, PSD, noise-model fit, "
               "Kalman validation, reports)",
               "sensornoise"};
  app.set_version_flag("--version", Version());
  app.require_subcommand(1);
  SetCommandLine(argc, argv);
  CommonFlags common;
  std::vector<Command> commands;
  RegisterSimulateCommand(app, commands, common);
  RegisterInfoCommand(app, commands, common);
  RegisterImportCommand(app, commands, common);
  RegisterAnalyzeCommand(app, commands, common);
  RegisterFitCommand(app, commands, common);
  RegisterValidateCommand(app, commands, common);
  RegisterExportCommand(app, commands, common);
  RegisterReportCommand(app, commands, common);
  RegisterRunCommand(app, commands, common);
  for (Command& c : commands) c.app->add_flag("--quiet,-q", common.quiet, "no progress text on stderr");

  int exit_code = 0;
  try {
    app.parse(argc, argv);
    for (Command& c : commands) {
      if (!c.app->parsed()) continue;
      const sn::Status status = c.run();
      if (!status) {
        std::fprintf(stderr, "sensornoise %s: %s\n", c.app->get_name().c_str(), status.error().message.c_str());
        exit_code = static_cast<int>(status.error().code);
      }
      break;
    }
  } catch (const CLI::CallForHelp& e) {
    exit_code = app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    exit_code = app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    exit_code = app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "sensornoise: usage error: %s (see sensornoise --help)\n", e.what());
    exit_code = static_cast<int>(sn::ErrorCode::kUsage);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "sensornoise: out of memory\n");
    exit_code = static_cast<int>(sn::ErrorCode::kInput);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sensornoise: internal error: %s\n", e.what());
    exit_code = 1;
  }
  return exit_code;
}
