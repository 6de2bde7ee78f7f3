#include "exports/export_text.h"

#include <cstdio>

#include "lib/message_text.h"

namespace sn::export_text {

std::string Number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  std::string s = buf;
  const std::size_t e = s.find_first_of("eE");
  const std::string mantissa = s.substr(0, e);
  if (mantissa.find('.') == std::string::npos) s.insert(mantissa.size(), ".0");
  // %g always writes the exponent's sign ("e-06", "e+20"), as YAML 1.1 needs.
  return s;
}

std::string YamlQuoted(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string Comment(std::string_view s) { return EscapeControl(s); }

std::string XmlComment(std::string_view s) {
  std::string t = EscapeControl(s);
  for (std::size_t at = t.find("--"); at != std::string::npos; at = t.find("--", at)) t.replace(at, 2, "- -");
  if (!t.empty() && t.back() == '-') t += ' ';  // a comment may not end in "--->"
  return t;
}

std::string XmlText(std::string_view s) {
  std::string out;
  for (const char c : EscapeControl(s)) {
    if (c == '&') {
      out += "&amp;";
    } else if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else {
      out += c;
    }
  }
  return out;
}

std::string JsonString(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

}  // namespace sn::export_text
