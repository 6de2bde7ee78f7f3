// What the executable arranges before any command runs (docs/reliability.md):
// standard streams that are open, SIGPIPE turned into write errors, the
// interruption handler for SIGINT/SIGTERM/SIGHUP, and the logging of the
// libraries we link (Ceres logs through glog) kept off stderr.
#pragma once

namespace sn::cli {

/// Call first in main(), before any thread starts.
///  * A closed fd 0/1/2 is reopened on /dev/null (read-only for stdout, so a
///    write to a closed stdout still fails and is reported, and no file we open
///    later can become fd 1).
///  * SIGPIPE is ignored: a closed pipe is a write error (exit 3), not a kill.
///  * SIGINT, SIGTERM and SIGHUP are blocked in every thread and taken by one
///    watcher thread, which stops the registered children, removes the
///    registered temporaries (lib/cleanup_registry.h), prints one line and ends
///    the process with 128 + the signal number (130, 143, 129).
///  * A crash inside libhdf5 while it parses a recording (a corrupted file
///    without checksums) is an input error: one line naming the file, exit 3.
void SetUpProcess(const char* program);

/// Flushes stdout and reports whether everything written to it arrived
/// (false on a full disk, a closed pipe, a closed stdout).
bool StandardOutputWritten();

}  // namespace sn::cli
