// What an interrupted command must not leave behind (docs/reliability.md):
// the temporary files and folders it is writing and the child processes it
// waits for. Writers register them while they exist; the interruption handler
// of the executable removes and stops whatever is registered at that moment.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <filesystem>

namespace sn {

/// Registers a temporary file or folder for the lifetime of this object. It does
/// not remove the path itself (its owner does, or renames it into place); it only
/// lets RemoveTemporariesAndStopChildren() find it.
class RegisteredTemporary {
 public:
  RegisteredTemporary() = default;
  explicit RegisteredTemporary(const std::filesystem::path& path);
  RegisteredTemporary(RegisteredTemporary&& other) noexcept;
  RegisteredTemporary& operator=(RegisteredTemporary&& other) noexcept;
  RegisteredTemporary(const RegisteredTemporary&) = delete;
  RegisteredTemporary& operator=(const RegisteredTemporary&) = delete;
  ~RegisteredTemporary();
  /// Forgets the path (it was renamed into place or removed).
  void Release();

 private:
  std::uint64_t id_ = 0;
};

/// Registers a running child process until the guard ends.
class RegisteredChild {
 public:
  explicit RegisteredChild(pid_t pid);
  RegisteredChild(const RegisteredChild&) = delete;
  RegisteredChild& operator=(const RegisteredChild&) = delete;
  ~RegisteredChild();

 private:
  pid_t pid_;
};

/// Sends SIGKILL to every registered child and removes every registered
/// temporary (folders with their content). For the handler of SIGINT, SIGTERM
/// and SIGHUP, which then ends the process; safe to call from any thread.
void RemoveTemporariesAndStopChildren();

/// The same from a crash handler: does nothing when another thread holds the
/// registry at that moment (it must never wait there).
void TryRemoveTemporariesAndStopChildren();

}  // namespace sn
