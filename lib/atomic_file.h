// Atomic output files (docs/reliability.md): the content goes to a temporary
// name in the destination's own directory, is flushed to disk, then renamed onto
// the destination, so a reader never sees a half-written file and a failed write
// leaves the previous file in place. Without permission to replace, the final
// step is a rename that fails when the name exists (renameat2 RENAME_NOREPLACE,
// else link(2)), so of two processes writing one new name exactly one wins and
// the other is told. Shared by every command and the report.
#pragma once

#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>

#include "lib/error.h"

namespace sn {

/// Whether a finished file may replace one that exists under its name.
enum class Replace { kNo, kYes };

/// Writes `content` to `path` atomically (temporary sibling + fsync + rename).
/// Fails with an input error naming the path and the system's reason when the
/// directory is not writable or the disk is full, or, with Replace::kNo, when
/// the name exists (also when it appeared while we wrote); the temporary file
/// is removed on every failure and on interruption.
Status WriteFileAtomically(const std::filesystem::path& path, std::string_view content,
                           Replace replace = Replace::kYes);

/// Moves an already complete file `from` onto `to` atomically; both must be on
/// the same file system (callers create `from` inside the output dir).
Status MoveFileAtomically(const std::filesystem::path& from, const std::filesystem::path& to,
                          Replace replace = Replace::kYes);

/// A temporary name for `target` in its own folder: "." + the first bytes of its
/// name + ".tmp-PID-N", always far below NAME_MAX.
std::filesystem::path TemporarySibling(const std::filesystem::path& target);

/// The checks before a command writes `path`: a name is given and is not a
/// folder; it does not exist unless `force`; and it is none of `inputs`,
/// compared by identity (device and inode, so another spelling, a hard link or
/// a symbolic link to an input is recognised), even with `force`.
Status CheckOutputPath(const std::filesystem::path& path, bool force,
                       std::initializer_list<std::filesystem::path> inputs = {});

/// Whether two names are the same file (device and inode); false when either is absent.
bool SameFile(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace sn
