#include "lib/hdf5_parse_guard.h"

namespace sn {
namespace {
thread_local const char* current_file = nullptr;
}  // namespace

Hdf5ParseScope::Hdf5ParseScope(const char* file_path) : previous_(current_file) { current_file = file_path; }
Hdf5ParseScope::~Hdf5ParseScope() { current_file = previous_; }

const char* FileBeingParsedByHdf5() { return current_file; }

}  // namespace sn
