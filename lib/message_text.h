// Text pieces of error messages and of the comments in written files. An error
// is one short line (docs/commands.md, exit codes), so a number is printed
// %g-style (std::to_string(1e308) has 309 digits) and quoted user text (a
// channel name, a key, a value) is cut and has its control characters escaped.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace sn {

/// %.6g: "1e+308", "0.001", "nan".
inline std::string FormatNumber(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

/// The text with every control character (C0 and DEL) written as an escape:
/// \n, \r, \t, or \xNN. Other bytes (UTF-8 included) pass unchanged.
inline std::string EscapeControl(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    }
  }
  return out;
}

/// User text for a message: control characters escaped and at most `max_chars`
/// of the original kept ("..." marks the cut), so hostile input cannot make
/// an error span lines or screens. Not quoted: the caller adds the quotes.
inline std::string Clip(std::string_view text, std::size_t max_chars = 60) {
  if (text.size() <= max_chars) return EscapeControl(text);
  std::size_t cut = max_chars;
  // Do not split a UTF-8 sequence: back up over continuation bytes.
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return EscapeControl(text.substr(0, cut)) + "...";
}

/// 'text', clipped.
inline std::string Quote(std::string_view text, std::size_t max_chars = 60) {
  return "'" + Clip(text, max_chars) + "'";
}

}  // namespace sn
