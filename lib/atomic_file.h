// Atomic output files (docs/formats.md, Model spec): the content goes to a temporary
// name in the destination's own directory, is flushed to disk, then renamed over
// the destination, so a reader never sees a half-written file and a failed write
// leaves the previous file in place. Shared by every command and the report.
#pragma once

#include <filesystem>
#include <string_view>

#include "lib/error.h"

namespace sn {

/// Writes `content` to `path` atomically (temporary sibling + fsync + rename(2)).
/// Fails with an input error naming the path and the system's reason when the
/// directory is not writable or the disk is full; the temporary file is removed.
Status WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

/// Moves an already complete file `from` onto `to` atomically (rename(2)); both
/// must be on the same file system (callers create `from` inside the output dir).
Status MoveFileAtomically(const std::filesystem::path& from, const std::filesystem::path& to);

/// Input error when `path` exists and `force` is false: nothing a user had is
/// replaced unless they asked.
Status CheckNotOverwriting(const std::filesystem::path& path, bool force);

}  // namespace sn
