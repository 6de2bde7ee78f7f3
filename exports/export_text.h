// Text pieces shared by the filter-parameter exports (filter_export.h): numbers
// every consumer's parser reads as floating point, and user text (channel
// names, paths, topics) made safe for the comment or value it lands in.
#pragma once

#include <string>
#include <string_view>

namespace sn::export_text {

/// `v` with 6 significant digits, always in a form YAML 1.1 resolves to a
/// float (PyYAML, which Kalibr uses, reads "2e-06" as a string: its float
/// pattern wants a '.' and a signed exponent): "2.0e-06", "100.0", "0.0015".
/// JSON, OpenCV FileStorage, SDF (xsd:double) and the ground stations read the
/// same text. `v` must be finite.
std::string Number(double v);

/// A YAML double-quoted scalar, always quoted: a topic "7" stays the string
/// "7", one holding ": " or "#" stays one value.
std::string YamlQuoted(std::string_view s);

/// For a '#' comment line: control characters escaped, so the text cannot
/// start a new line the consumer parses.
std::string Comment(std::string_view s);

/// For an XML comment: as Comment, and "--" (not allowed inside one) broken up.
std::string XmlComment(std::string_view s);

/// For XML character data: & < > escaped, control characters escaped.
std::string XmlText(std::string_view s);

/// A JSON string literal.
std::string JsonString(std::string_view s);

}  // namespace sn::export_text
