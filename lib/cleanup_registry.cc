#include "lib/cleanup_registry.h"

#include <signal.h>

#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <thread>

namespace sn {
namespace {

struct Registry {
  std::mutex mutex;
  std::uint64_t next_id = 1;
  std::map<std::uint64_t, std::filesystem::path> temporaries;
  std::set<pid_t> children;
};

// Never destroyed: the interruption handler may run while static objects of
// other translation units are being destroyed at exit.
Registry& TheRegistry() {
  static auto* registry = new Registry;
  return *registry;
}

}  // namespace

RegisteredTemporary::RegisteredTemporary(const std::filesystem::path& path) {
  Registry& r = TheRegistry();
  std::lock_guard lock(r.mutex);
  id_ = r.next_id++;
  r.temporaries.emplace(id_, path);
}

RegisteredTemporary::RegisteredTemporary(RegisteredTemporary&& other) noexcept : id_(other.id_) { other.id_ = 0; }

RegisteredTemporary& RegisteredTemporary::operator=(RegisteredTemporary&& other) noexcept {
  if (this != &other) {
    Release();
    id_ = other.id_;
    other.id_ = 0;
  }
  return *this;
}

RegisteredTemporary::~RegisteredTemporary() { Release(); }

void RegisteredTemporary::Release() {
  if (id_ == 0) return;
  Registry& r = TheRegistry();
  std::lock_guard lock(r.mutex);
  r.temporaries.erase(id_);
  id_ = 0;
}

RegisteredChild::RegisteredChild(pid_t pid) : pid_(pid) {
  Registry& r = TheRegistry();
  std::lock_guard lock(r.mutex);
  r.children.insert(pid_);
}

RegisteredChild::~RegisteredChild() {
  Registry& r = TheRegistry();
  std::lock_guard lock(r.mutex);
  r.children.erase(pid_);
}

namespace {
void RemoveAndStop(Registry& r) {
  // Children first, and with SIGKILL: a gnuplot still writing into a
  // temporary folder would otherwise recreate files in it. Removal runs twice,
  // the second time after the children have certainly stopped.
  for (pid_t pid : r.children) ::kill(pid, SIGKILL);
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1 && !r.children.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (const auto& [id, path] : r.temporaries) {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  }
  r.temporaries.clear();
}
}  // namespace

void RemoveTemporariesAndStopChildren() {
  Registry& r = TheRegistry();
  std::lock_guard lock(r.mutex);
  RemoveAndStop(r);
}

void TryRemoveTemporariesAndStopChildren() {
  Registry& r = TheRegistry();
  std::unique_lock lock(r.mutex, std::try_to_lock);
  if (lock.owns_lock()) RemoveAndStop(r);
}

}  // namespace sn
