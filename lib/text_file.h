#pragma once
// One bounded reader for every text file the tool reads whole (model and
// params files, spec files, fleet lists, results.json, analysis.json,
// unit.json). A path may name a pipe (`--spec <(...)`), so the size is not
// taken from the file system: at most max_bytes are read, and a file that has
// more is refused, never grown into memory (`--spec /dev/zero`).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "lib/error.h"

namespace sn {

/// Limits by kind of file, far above any real one.
inline constexpr std::uintmax_t kMaxSmallTextBytes = 16ull << 20;     ///< model, spec, list and unit files: 16 MiB
inline constexpr std::uintmax_t kMaxResultTextBytes = 2048ull << 20;  ///< results.json, analysis.json: 2 GiB

/// The whole text of `path`. Input errors: "PATH: cannot open the WHAT",
/// "PATH: not a file" for a folder, "PATH: the WHAT is larger than N MiB",
/// and read errors, each naming the path.
Expected<std::string> ReadTextFile(const std::filesystem::path& path, std::uintmax_t max_bytes, std::string_view what);

}  // namespace sn
