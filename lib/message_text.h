// Text pieces of error messages and of the comments in written files. An error
// is one short line (docs/commands.md, exit codes), so a number is printed
// %g-style (std::to_string(1e308) has 309 digits) and quoted user text (a
// channel name, a key, a value) is cut and has its control characters escaped.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

namespace sn {

/// %.6g: "1e+308", "0.001", "nan".
/// The finite number > 0 that is the whole of `text` ("2.5", "1e3"), or
/// nullopt (empty text, trailing characters, nan, inf, zero, negative): the
/// parse of a flag's positive number.
inline std::optional<double> ParsePositiveNumber(std::string_view text) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v) || v <= 0.0) return std::nullopt;
  return v;
}

inline std::string FormatNumber(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", value);
  return buf;
}

/// Length of the well-formed UTF-8 sequence at the start of `text` (RFC 3629:
/// no overlong forms, no surrogates, at most U+10FFFF), or 0 when there is none.
inline std::size_t Utf8SequenceLength(std::string_view text) {
  if (text.empty()) return 0;
  const auto b0 = static_cast<unsigned char>(text[0]);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3;
    if (b0 == 0xE0) lo = 0xA0;
    if (b0 == 0xED) hi = 0x9F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4;
    if (b0 == 0xF0) lo = 0x90;
    if (b0 == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (text.size() < n) return 0;
  for (std::size_t i = 1; i < n; ++i) {
    const auto b = static_cast<unsigned char>(text[i]);
    if (b < (i == 1 ? lo : 0x80) || b > (i == 1 ? hi : 0xBF)) return 0;
  }
  return n;
}

/// Whether `text` is well-formed UTF-8 (what JSON, YAML and a terminal take).
inline bool IsValidUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = Utf8SequenceLength(text.substr(i));
    if (n == 0) return false;
    i += n;
  }
  return true;
}

/// The text with every control character (C0 and DEL) and every byte that is
/// not part of well-formed UTF-8 written as an escape: \n, \r, \t, or \xNN.
/// Well-formed UTF-8 passes unchanged.
inline std::string EscapeControl(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80) {
      if (const std::size_t n = Utf8SequenceLength(text.substr(i)); n > 0) {
        out.append(text.substr(i, n));
        i += n;
        continue;
      }
    }
    ++i;
    if (u >= 0x20 && u < 0x7f) {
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

/// An error message as one readable line, the way the command line prints it
/// and the Python module raises it: control characters of file contents or
/// names (a units attribute with a newline) escaped, a message that quotes a
/// huge field cut.
inline std::string OneLine(const std::string& message) {
  constexpr std::size_t kMaxBytes = 1000;
  std::string out = EscapeControl(message);
  if (out.size() > kMaxBytes) out = out.substr(0, kMaxBytes) + " [...]";
  return out;
}

}  // namespace sn
