#include "workbench/report/report.h"

#include <fmt/format.h>

#include "lib/atomic_file.h"
#include "workbench/report/html_report.h"
#include "workbench/report/markdown_report.h"
#include "workbench/report/report_document.h"

namespace sn::report {

Expected<ReportSummary> WriteReport(const std::filesystem::path& outdir, const ReportOptions& options) {
  auto data = ReadResults(outdir / "results.json");
  if (!data) return std::unexpected(data.error());
  return WriteReport(*data, outdir, options);
}

Expected<ReportSummary> WriteReport(const RunResult& run, const std::filesystem::path& outdir,
                                    const ReportOptions& options) {
  if (run.channels.empty()) return InputError(fmt::format("{}: no channel; nothing to report", outdir.string()));
  return WriteReport(ReportDataOf(run), outdir, options);
}

Expected<ReportSummary> WriteReport(const ReportData& data, const std::filesystem::path& outdir,
                                    const ReportOptions& options) {
  if (!std::filesystem::is_directory(outdir)) {
    return InputError(fmt::format("{}: not a directory", outdir.string()));
  }
  auto figures = MakeFigures(data, outdir, options.figures);
  if (!figures) return std::unexpected(figures.error());
  const Document doc = BuildDocument(data, *figures);

  ReportSummary summary;
  summary.html = outdir / "report.html";
  summary.markdown = outdir / "report.md";
  if (auto s = WriteFileAtomically(summary.html, RenderHtml(doc)); !s) return std::unexpected(s.error());
  if (auto s = WriteFileAtomically(summary.markdown, RenderMarkdown(doc)); !s) return std::unexpected(s.error());
  for (const SignalFigures& sf : *figures) {
    for (const auto* f : {&sf.adev, &sf.psd, &sf.fit_quality, &sf.validation}) {
      if (!f->has_value()) continue;
      summary.figures.push_back(outdir / (*f)->svg_file);
      summary.figures.push_back(outdir / (*f)->png_file);
    }
  }
  return summary;
}

}  // namespace sn::report
