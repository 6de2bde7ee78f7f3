// SHA-256 of a file for the report's provenance, by the system's openssl
// (or GNU coreutils' sha256sum): well-kept implementations, no new library.
#pragma once

#include <string>

#include "lib/error.h"

namespace sn {

/// Lower-case hex digest; an input error when neither tool runs.
Expected<std::string> Sha256OfFile(const std::string& path);

}  // namespace sn
