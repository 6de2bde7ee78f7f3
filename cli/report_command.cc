// sensornoise report OUTDIR: rebuilds report.html, report.md and figures/ from
// OUTDIR/results.json alone.
#include <cstdio>
#include <filesystem>

#include "cli/command.h"
#include "lib/output_folder.h"
#include "workbench/report/report.h"

namespace sn::cli {
namespace {

struct ReportCommandOptions {
  std::string outdir;
};

Status Run(const ReportCommandOptions& o) {
  namespace fs = std::filesystem;
  if (o.outdir.empty()) return UsageError("the folder name is empty");
  auto data = report::ReadResults(fs::path(o.outdir) / "results.json");
  if (!data) return std::unexpected(data.error());
  // The report is rebuilt aside and published at once: the folder keeps its
  // previous report until the new one is complete, and a concurrent run or
  // report on the same folder is refused.
  OutputFolderOptions folder_options;
  folder_options.force = true;  // rebuilding the report is what was asked
  folder_options.completion_name = "report.html";
  auto output = OutputFolder::Open(o.outdir, folder_options);
  if (!output) return std::unexpected(output.error());
  auto summary = report::WriteReport(*data, output->staging());
  if (!summary) return std::unexpected(summary.error());
  if (auto published = output->Publish(); !published) return published;
  const fs::path dir(o.outdir);
  std::printf("%s\n%s\n", (dir / "report.html").c_str(), (dir / "report.md").c_str());
  return {};
}

}  // namespace

void RegisterReportCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags&) {
  auto options = std::make_shared<ReportCommandOptions>();
  CLI::App* app = root.add_subcommand("report", "rebuild report.html, report.md and figures/ from OUTDIR/results.json");
  app->add_option("outdir", options->outdir, "a folder written by sensornoise run (or holding a results.json)")
      ->required();
  commands.push_back({app, [options] { return Run(*options); }});
}

}  // namespace sn::cli
