#include "workbench/tool_version.h"

namespace sn {

const char* ToolVersion() { return SN_VERSION; }

}  // namespace sn
