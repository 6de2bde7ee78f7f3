#include "workbench/report/markdown_report.h"

#include <algorithm>

#include <fmt/format.h>

namespace sn::report {
namespace {

std::string Fence(std::string_view code) {
  std::size_t longest = 0, run = 0;
  for (char c : code) {
    run = c == '`' ? run + 1 : 0;
    longest = std::max(longest, run);
  }
  return std::string(std::max<std::size_t>(3, longest + 1), '`');
}

void TableMd(const Table& t, std::string& out) {
  if (t.header.empty()) return;
  out += "|";
  for (const std::string& h : t.header) out += " " + MarkdownEscape(h) + " |";
  out += "\n|";
  for (std::size_t i = 0; i < t.header.size(); ++i) out += " --- |";
  out += "\n";
  for (const auto& row : t.rows) {
    out += "|";
    for (std::size_t i = 0; i < t.header.size(); ++i) {
      out += " " + (i < row.size() ? MarkdownEscape(row[i]) : std::string()) + " |";
    }
    out += "\n";
  }
  out += "\n";
}

}  // namespace

std::string MarkdownEscape(std::string_view text, bool at_block_start) {
  // Always special inline; the rest only matters at the start of a block.
  static constexpr std::string_view kInline = "\\`*_[]<>|~&";
  static constexpr std::string_view kLeading = "#+-=";
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n' || c == '\r') {
      out += ' ';
    } else if (kInline.find(c) != std::string_view::npos ||
               (at_block_start && i == 0 && kLeading.find(c) != std::string_view::npos)) {
      out += '\\';
      out += c;
    } else {
      out += c;
    }
  }
  // "1. text" at the start would become an ordered list.
  const std::size_t digits = out.find_first_not_of("0123456789");
  if (at_block_start && digits != std::string::npos && digits > 0 && (out[digits] == '.' || out[digits] == ')')) {
    out.insert(digits, "\\");
  }
  return out;
}

std::string RenderMarkdown(const Document& doc) {
  std::string out;
  for (const Block& b : doc.blocks) {
    switch (b.kind) {
      case Block::Kind::kHeading:
        out += std::string(static_cast<std::size_t>(std::clamp(b.level, 1, 6)), '#') + " " + MarkdownEscape(b.text) +
               "\n\n";
        break;
      case Block::Kind::kParagraph:
        if (b.tone == Block::Tone::kPass || b.tone == Block::Tone::kFail) {
          out += "**" + MarkdownEscape(b.text) + "**\n\n";
        } else if (b.tone == Block::Tone::kNote) {
          out += "*" + MarkdownEscape(b.text) + "*\n\n";
        } else {
          out += MarkdownEscape(b.text, true) + "\n\n";
        }
        break;
      case Block::Kind::kList:
        for (const std::string& item : b.items) out += "- " + MarkdownEscape(item) + "\n";
        out += "\n";
        break;
      case Block::Kind::kTable:
        TableMd(b.table, out);
        break;
      case Block::Kind::kFigure:
        if (b.figure != nullptr) {
          // The file name is ours (figures/<safe stem>.png): no escaping needed in the link target.
          out += fmt::format("![{}]({})\n\n*{}.* {}\n\n", MarkdownEscape(b.figure->title), b.figure->png_file,
                             MarkdownEscape(b.figure->title), MarkdownEscape(b.figure->caption));
        }
        break;
      case Block::Kind::kCode: {
        const std::string fence = Fence(b.text);
        out += fence + b.anchor + "\n" + b.text;
        if (!b.text.empty() && b.text.back() != '\n') out += "\n";
        out += fence + "\n\n";
        break;
      }
    }
  }
  return out;
}

}  // namespace sn::report
