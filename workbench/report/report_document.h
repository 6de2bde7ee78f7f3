// The report's content as a small format-neutral document (headings,
// paragraphs, lists, tables, figures, code), built once from ReportData and
// rendered twice: to self-contained HTML and to Markdown. One builder keeps
// report.html and report.md saying exactly the same thing.
#pragma once

#include <string>
#include <vector>

#include "workbench/report/figures.h"
#include "workbench/report/report_model.h"

namespace sn::report {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< plain text cells
};

struct Block {
  enum class Kind { kHeading, kParagraph, kList, kTable, kFigure, kCode };
  /// A paragraph's emphasis: kPass/kFail colour a verdict, kNote is a side remark.
  enum class Tone { kNone, kPass, kFail, kNote };
  Kind kind = Kind::kParagraph;
  int level = 2;       ///< heading level (1..4)
  std::string text;    ///< heading, paragraph, code text; plain (renderers escape)
  std::string anchor;  ///< heading id for the table of contents
  Tone tone = Tone::kNone;
  std::vector<std::string> items;  ///< list items
  Table table;
  const Figure* figure = nullptr;  ///< kFigure: owned by the SignalFigures passed to the builder
};

struct Document {
  std::string title;
  std::vector<Block> blocks;
};

/// Builds the report: summary, recording, conventions, per signal (figures,
/// FFT lines, parameter tables, IEEE-952 read-offs, validation), exports,
/// provenance. Sections whose data is absent say so in one line or are left out.
/// `figures` must outlive the document (blocks point into it).
Document BuildDocument(const ReportData& data, const std::vector<SignalFigures>& figures);

/// "0.010002 ± 0.000012", "(1.4142 ± 0.0021)×10⁻³"; without a finite stderr,
/// five significant digits. Exposed for the tests.
std::string FormatWithUncertainty(double value, double stderr_value);

}  // namespace sn::report
