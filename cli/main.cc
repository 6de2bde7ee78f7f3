// sensornoise: characterise the stochastic errors of inertial sensors.
// main() parses, dispatches to one subcommand, and maps errors to the
// contract's exit codes (docs/commands.md, Exit codes): 0 ok, 2 usage, 3 input,
// 4 numerical, 5 strict validation failed. One line on stderr per failure.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/process_setup.h"
#include "lib/message_text.h"
#include "workbench/tool_version.h"

namespace sn::cli {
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
// The input a failed command was working on, for messages that have no file
// of their own (out of memory): its positional argument.
std::string InputOf(CLI::App* app) {
  for (const CLI::Option* option : app->get_options()) {
    if (option->get_positional() && option->count() > 0) return option->as<std::string>();
  }
  return "";
}

}  // namespace sn::cli

int main(int argc, char** argv) {
  using namespace sn::cli;
  SetUpProcess(argc > 0 ? argv[0] : "sensornoise");
  CLI::App app{
      "sensornoise: characterise inertial-sensor noise (Allan variance, PSD, noise-model fit, "
      "Kalman validation, reports)",
      "sensornoise"};
  app.set_version_flag("--version", sn::ToolVersion());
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
  RegisterFleetCommand(app, commands, common);
  RegisterPlanCommand(app, commands, common);
  for (Command& c : commands) c.app->add_flag("--quiet,-q", common.quiet, "no progress text on stderr");

  int exit_code = 0;
  CLI::App* running = &app;
  try {
    app.parse(argc, argv);
    for (Command& c : commands) {
      if (!c.app->parsed()) continue;
      running = c.app;
      const sn::Status status = c.run();
      if (!status) {
        // An empty message: the line was printed elsewhere (an MPI rank other than 0).
        if (!status.error().message.empty())
          std::fprintf(stderr, "sensornoise %s: %s\n", c.app->get_name().c_str(),
                       sn::OneLine(status.error().message).c_str());
        exit_code = static_cast<int>(status.error().code);
      } else if (!StandardOutputWritten()) {
        std::fprintf(stderr, "sensornoise %s: cannot write to standard output: %s\n", c.app->get_name().c_str(),
                     std::strerror(errno));
        exit_code = static_cast<int>(sn::ErrorCode::kInput);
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
    std::fprintf(stderr, "sensornoise: usage error: %s (see sensornoise --help)\n", sn::OneLine(e.what()).c_str());
    exit_code = static_cast<int>(sn::ErrorCode::kUsage);
  } catch (const std::bad_alloc&) {
    const std::string input = running != &app ? InputOf(running) : "";
    std::fprintf(stderr, "sensornoise %s: %sout of memory (lower --max-memory or --jobs, or raise the memory limit)\n",
                 running->get_name().c_str(), input.empty() ? "" : sn::OneLine(input + ": ").c_str());
    exit_code = static_cast<int>(sn::ErrorCode::kInput);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sensornoise: internal error: %s\n", sn::OneLine(e.what()).c_str());
    exit_code = 1;
  }
  return exit_code;
}
