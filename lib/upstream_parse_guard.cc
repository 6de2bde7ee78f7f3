#include "lib/upstream_parse_guard.h"

namespace sn {
namespace {
thread_local const char* current_library = nullptr;
thread_local const char* current_file = nullptr;
}  // namespace

UpstreamParseScope::UpstreamParseScope(const char* library, const char* file_path)
    : previous_library_(current_library), previous_file_(current_file) {
  current_library = library;
  current_file = file_path;
}

UpstreamParseScope::~UpstreamParseScope() {
  current_library = previous_library_;
  current_file = previous_file_;
}

const char* FileBeingParsedUpstream() { return current_file; }
const char* LibraryParsingUpstream() { return current_library; }

}  // namespace sn
