#include "cli/process_setup.h"

#include <fcntl.h>
#include <glog/logging.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <thread>

#include "lib/cleanup_registry.h"
#include "lib/upstream_parse_guard.h"

namespace sn::cli {
namespace {

void ReopenIfClosed(int fd, int flags) {
  if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) return;
  const int opened = ::open("/dev/null", flags);
  if (opened >= 0 && opened != fd) {
    ::dup2(opened, fd);
    ::close(opened);
  }
}

const char* SignalName(int sig) {
  switch (sig) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "a signal";
  }
}

// libhdf5 can crash on corrupted metadata of a file without checksums, and
// librosbag on corrupted offsets inside a bag's chunks
// (tests/fuzz/upstream/README.md). A crash while a reader has handed a file to
// one of them is that file's fault: one line, the temporaries removed, exit 3.
// Any other crash is ours and stays a crash (default action, core dump).
void OnCrash(int sig) {
  if (const char* file = FileBeingParsedUpstream()) {
    TryRemoveTemporariesAndStopChildren();
    const char* library = LibraryParsingUpstream();
    const char* parts[] = {"sensornoise: ", file, ": ", library != nullptr ? library : "a parser library",
                           " crashed parsing this file (corrupted data it does not check); nothing was written\n"};
    for (const char* p : parts) {
      [[maybe_unused]] const auto ignored = ::write(2, p, std::strlen(p));
    }
    ::_exit(3);
  }
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace

void SetUpProcess(const char* program) {
  // Lowest fd first, so that each open() below lands on the closed one.
  ReopenIfClosed(0, O_RDONLY);
  ReopenIfClosed(1, O_RDONLY);
  ReopenIfClosed(2, O_WRONLY);
  ::signal(SIGPIPE, SIG_IGN);
  // A file-size limit (RLIMIT_FSIZE) is a full disk to us: a write error, not a kill.
  ::signal(SIGXFSZ, SIG_IGN);
  struct sigaction crash {};
  crash.sa_handler = OnCrash;
  sigemptyset(&crash.sa_mask);
  crash.sa_flags = SA_RESETHAND;
  for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) sigaction(s, &crash, nullptr);

  // glog (through Ceres) would print warnings of numerical trouble that our
  // error values already report; only a fatal message may reach stderr.
  google::InitGoogleLogging(program);
  FLAGS_minloglevel = google::GLOG_FATAL;
  FLAGS_logtostderr = true;

  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, s);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread([set] {
    int sig = 0;
    while (sigwait(&set, &sig) != 0) {
    }
    RemoveTemporariesAndStopChildren();
    char line[96];
    const int n = std::snprintf(line, sizeof line, "sensornoise: interrupted by %s; unfinished output removed\n",
                                SignalName(sig));
    if (n > 0) {
      [[maybe_unused]] const auto ignored = ::write(2, line, static_cast<std::size_t>(n));
    }
    ::_exit(128 + sig);
  }).detach();
}

bool StandardOutputWritten() {
  std::cout.flush();
  const bool ok = std::fflush(stdout) == 0 && !std::ferror(stdout) && !std::cout.fail();
  return ok;
}

}  // namespace sn::cli
