// SHA-256 of a file for the report's provenance, by the system's sha256sum
// (GNU coreutils): a well-kept implementation, no new library dependency.
#pragma once

#include <string>

#include "lib/error.h"

namespace sn {

/// Lower-case hex digest; an input error when sha256sum is missing or fails.
Expected<std::string> Sha256OfFile(const std::string& path);

}  // namespace sn
