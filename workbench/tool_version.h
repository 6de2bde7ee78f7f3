// The version written into every result file (results.json, params.yaml, the
// exports) and printed by `sensornoise --version`: the project's, from CMake.
#pragma once

namespace sn {

const char* ToolVersion();

}  // namespace sn
