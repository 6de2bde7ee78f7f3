// Output files are written atomically (contract.md section 2): a temporary
// name in the same folder, then rename, so a failed run never leaves a
// half-written result in place of a good one.
#pragma once

#include <string>
#include <string_view>

#include "lib/error.h"

namespace sn::cli {

/// Writes `contents` to `path` via a temporary file and rename.
Status WriteFileAtomically(const std::string& path, std::string_view contents);

/// Input error when `path` exists and `force` is false.
Status CheckNotOverwriting(const std::string& path, bool force);

}  // namespace sn::cli
