// sensornoise report OUTDIR: rebuilds report.html, report.md and figures/ from
// OUTDIR/results.json alone.
#include <cstdio>

#include "cli/command.h"
#include "cli/report/report.h"

namespace sn::cli {
namespace {

struct ReportCommandOptions {
  std::string outdir;
};

Status Run(const ReportCommandOptions& o) {
  auto summary = report::WriteReport(o.outdir);
  if (!summary) return std::unexpected(summary.error());
  std::printf("%s\n%s\n", summary->html.string().c_str(), summary->markdown.string().c_str());
  return {};
}

}  // namespace

void RegisterReportCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags&) {
  auto options = std::make_shared<ReportCommandOptions>();
  CLI::App* app = root.add_subcommand("report", "rebuild report.html, report.md and figures/ from OUTDIR/results.json");
  app->add_option("outdir", options->outdir, "a folder written by sensornoise run (or holding a results.json)")->required();
  commands.push_back({app, [options] { return Run(*options); }});
}

}  // namespace sn::cli
