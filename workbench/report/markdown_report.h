// report.md: the same content as report.html in CommonMark/GFM (pipe tables),
// figures as PNG files referenced relative to the report (figures/*.png).
#pragma once

#include <string>
#include <string_view>

#include "workbench/report/report_document.h"

namespace sn::report {

/// Renders the document to Markdown. Text from results.json is escaped so that
/// it cannot start markup (MarkdownEscape); code goes into fences longer than
/// any backtick run inside it.
std::string RenderMarkdown(const Document& document);

/// Backslash-escapes the CommonMark characters that start inline markup
/// (\ ` * _ [ ] < > | ~ &: emphasis, code, links, raw HTML, table cells,
/// entities); with `at_block_start` also a leading # + - = and "1." that would
/// start a heading or list. Newlines become spaces.
std::string MarkdownEscape(std::string_view text, bool at_block_start = false);

}  // namespace sn::report
