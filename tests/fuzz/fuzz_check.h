// What the fuzz targets share: an invariant check that aborts (so libFuzzer
// records the input as a crash) and the rule that an error is one short line.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string_view>

namespace sn::fuzz {

inline void Check(bool ok, const char* what, std::string_view detail = {}) {
  if (ok) return;
  std::fprintf(stderr, "fuzz invariant violated: %s: %.*s\n", what, static_cast<int>(detail.size() > 400 ? 400 : detail.size()),
               detail.data());
  std::abort();
}

/// Error messages end up as the one stderr line of the CLI: no line breaks.
inline void CheckOneLine(std::string_view message) {
  Check(message.find('\n') == std::string_view::npos, "an error message has a line break", message);
}

}  // namespace sn::fuzz
