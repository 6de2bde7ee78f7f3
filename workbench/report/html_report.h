// report.html: one self-contained file (inline CSS and SVG figures, no script,
// no external URL), readable offline and from a mail attachment, printable on A4.
#pragma once

#include <string>
#include <string_view>

#include "workbench/report/report_document.h"

namespace sn::report {

/// Renders the document to HTML5. Every text from results.json is escaped
/// (HtmlEscape); figures are embedded as their inline SVG.
std::string RenderHtml(const Document& document);

/// Escapes &, <, >, " and ' for HTML text and attribute values.
std::string HtmlEscape(std::string_view text);

}  // namespace sn::report
