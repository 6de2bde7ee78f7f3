// What the fuzz targets share: an invariant check that aborts (so libFuzzer
// records the input as a crash) and the rule that an error is one line.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace sn::fuzz {

/// Prints `what` and the first 400 bytes of `detail` (control bytes as \xHH, so
/// the report shows them) and aborts unless `ok`.
inline void Check(bool ok, const char* what, std::string_view detail = {}) {
  if (ok) return;
  std::fprintf(stderr, "fuzz invariant violated: %s: ", what);
  for (std::size_t i = 0; i < detail.size() && i < 400; ++i) {
    const auto c = static_cast<unsigned char>(detail[i]);
    if (c < 0x20 || c == 0x7f)
      std::fprintf(stderr, "\\x%02x", c);
    else
      std::fputc(c, stderr);
  }
  std::fputc('\n', stderr);
  std::abort();
}

/// Error messages end up as the one stderr line of the CLI: no line breaks.
inline void CheckOneLine(std::string_view message) {
  Check(message.find('\n') == std::string_view::npos, "an error message has a line break", message);
}

}  // namespace sn::fuzz
