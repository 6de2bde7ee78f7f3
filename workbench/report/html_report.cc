#include "workbench/report/html_report.h"

#include <algorithm>

#include <fmt/format.h>

namespace sn::report {
namespace {

// A4 portrait text width is about 17 cm; max-width keeps screen and print alike.
constexpr const char* kStyle = R"css(
:root { color-scheme: light; }
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; font-size: 14px; line-height: 1.45;
       color: #1a1a1a; background: #ffffff; max-width: 1180px; margin: 0 auto; padding: 24px 28px; }
h1 { font-size: 24px; border-bottom: 2px solid #0072B2; padding-bottom: 6px; }
h2 { font-size: 20px; margin-top: 34px; border-bottom: 1px solid #cccccc; padding-bottom: 3px; }
h3 { font-size: 17px; margin-top: 24px; }
h4 { font-size: 15px; margin-top: 18px; }
table { border-collapse: collapse; margin: 8px 0 14px 0; font-size: 13px; }
th, td { border: 1px solid #c8c8c8; padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: #eef3f8; }
td { font-variant-numeric: tabular-nums; }
figure { margin: 12px 0 20px 0; page-break-inside: avoid; }
figure svg { width: 100%; height: auto; display: block; border: 1px solid #e2e2e2; }
figcaption { font-size: 12.5px; color: #444444; margin-top: 4px; }
pre { background: #f6f6f6; border: 1px solid #dddddd; padding: 8px 10px; overflow-x: auto; font-size: 12px; }
p.note { color: #555555; font-style: italic; }
p.pass { color: #005a32; background: #e5f5ec; border-left: 5px solid #009E73; padding: 4px 10px; font-weight: bold; }
p.fail { color: #7a1f00; background: #fbe9e1; border-left: 5px solid #D55E00; padding: 4px 10px; font-weight: bold; }
nav ul { columns: 2; }
@media print { body { max-width: none; padding: 0; } h2 { page-break-after: avoid; } }
)css";

void TableHtml(const Table& t, std::string& out) {
  out += "<table>\n<thead><tr>";
  for (const std::string& h : t.header) out += "<th>" + HtmlEscape(h) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (const auto& row : t.rows) {
    out += "<tr>";
    for (const std::string& cell : row) out += "<td>" + HtmlEscape(cell) + "</td>";
    out += "</tr>\n";
  }
  out += "</tbody>\n</table>\n";
}

void Contents(const Document& doc, std::string& out) {
  out += "<nav><h2>Contents</h2><ul>\n";
  for (const Block& b : doc.blocks) {
    if (b.kind == Block::Kind::kHeading && b.level == 2 && !b.anchor.empty()) {
      out += fmt::format("<li><a href=\"#{}\">{}</a></li>\n", HtmlEscape(b.anchor), HtmlEscape(b.text));
    }
  }
  out += "</ul></nav>\n";
}

}  // namespace

std::string HtmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string RenderHtml(const Document& doc) {
  std::string out;
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<title>" + HtmlEscape(doc.title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  bool contents_done = false;
  for (const Block& b : doc.blocks) {
    switch (b.kind) {
      case Block::Kind::kHeading: {
        // The table of contents goes before the first level-2 heading.
        if (b.level == 2 && !contents_done) {
          Contents(doc, out);
          contents_done = true;
        }
        const int level = std::clamp(b.level, 1, 6);
        if (b.anchor.empty()) {
          out += fmt::format("<h{0}>{1}</h{0}>\n", level, HtmlEscape(b.text));
        } else {
          out += fmt::format("<h{0} id=\"{1}\">{2}</h{0}>\n", level, HtmlEscape(b.anchor), HtmlEscape(b.text));
        }
        break;
      }
      case Block::Kind::kParagraph: {
        const char* cls = b.tone == Block::Tone::kPass   ? " class=\"pass\""
                          : b.tone == Block::Tone::kFail ? " class=\"fail\""
                          : b.tone == Block::Tone::kNote ? " class=\"note\""
                                                         : "";
        out += fmt::format("<p{}>{}</p>\n", cls, HtmlEscape(b.text));
        break;
      }
      case Block::Kind::kList:
        out += "<ul>\n";
        for (const std::string& item : b.items) out += "<li>" + HtmlEscape(item) + "</li>\n";
        out += "</ul>\n";
        break;
      case Block::Kind::kTable:
        TableHtml(b.table, out);
        break;
      case Block::Kind::kFigure:
        if (b.figure != nullptr) {
          out += fmt::format("<figure id=\"fig-{}\">\n", HtmlEscape(b.figure->id));
          out += b.figure->inline_svg;
          out += fmt::format("\n<figcaption><b>{}.</b> {}</figcaption>\n</figure>\n", HtmlEscape(b.figure->title),
                             HtmlEscape(b.figure->caption));
        }
        break;
      case Block::Kind::kCode:
        out += "<pre><code>" + HtmlEscape(b.text) + "</code></pre>\n";
        break;
    }
  }
  out += "</body>\n</html>\n";
  return out;
}

}  // namespace sn::report
