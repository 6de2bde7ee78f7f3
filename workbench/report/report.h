// `sensornoise report OUTDIR` and the last stage of `sensornoise run`: rebuilds
// OUTDIR/report.html, OUTDIR/report.md and OUTDIR/figures/ (SVG + PNG) from
// the run result alone: in memory, or OUTDIR/results.json (docs/results.md).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "lib/error.h"
#include "workbench/report/figures.h"
#include "workbench/report/report_model.h"

namespace sn::report {

struct ReportOptions {
  FigureOptions figures;  ///< gnuplot executable, figure sizes
};

/// What WriteReport produced, for the CLI's final message.
struct ReportSummary {
  std::filesystem::path html;                  ///< OUTDIR/report.html
  std::filesystem::path markdown;              ///< OUTDIR/report.md
  std::vector<std::filesystem::path> figures;  ///< every SVG and PNG written
};

/// Reads `outdir`/results.json and writes the report next to it. Every file is
/// written atomically (temporary name in the same directory, then rename), so
/// a failure leaves the previous report in place.
/// Fails with an input error when results.json is missing or malformed (the
/// message names the JSON path), gnuplot is not installed or fails, or OUTDIR
/// is not writable.
Expected<ReportSummary> WriteReport(const std::filesystem::path& outdir, const ReportOptions& options = {});

/// The same from the run result in memory (the last stage of `run`).
Expected<ReportSummary> WriteReport(const RunResult& run, const std::filesystem::path& outdir,
                                    const ReportOptions& options = {});

/// The same from an already built ReportData (for callers that hold it).
Expected<ReportSummary> WriteReport(const ReportData& data, const std::filesystem::path& outdir,
                                    const ReportOptions& options = {});

}  // namespace sn::report
